// The stop signals' handler: async-signal-safe, so it only records the request.
#include "commands/stop_signal.h"

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>

namespace noisefarm::cli {
namespace {

// Repeats within a second of the first stop are the same request: `timeout`, and farm
// schedulers, signal the process and then its whole process group, so one stop often arrives
// twice.
std::atomic<int> g_stop_signal{0};
std::atomic<std::int64_t> g_first_stop_ns{0};
constexpr std::int64_t kRepeatedStopNs = 1'000'000'000;

void onStopSignal(int signal_number) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe, unlike std::chrono's clocks
  const std::int64_t now_ns = std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
  std::int64_t unset = 0;
  if (g_first_stop_ns.compare_exchange_strong(unset, now_ns)) {
    g_stop_signal = signal_number;
  } else if (now_ns - unset >= kRepeatedStopNs) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

}  // namespace

void catchStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGHUP, onStopSignal);  // a closed terminal or ssh session: stop as cleanly
}

int stopSignal() { return g_stop_signal.load(); }

int reportStop(std::size_t rendered, std::size_t total) {
  std::fprintf(stderr, "ERROR: stopped by %s: %zu of %zu frames rendered\n",
               stopSignal() == SIGINT   ? "SIGINT"
               : stopSignal() == SIGHUP ? "SIGHUP"
                                        : "SIGTERM",
               rendered, total);
  return 128 + stopSignal();
}

}  // namespace noisefarm::cli
