// SPDX-License-Identifier: Apache-2.0
// The stop signals' handler, async-signal-safe, so it only records the request; and the
// deadline a clean stop has.
#include "commands/stop_signal.h"

#include <semaphore.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <thread>

#include "noisefarm/output.h"

namespace noisefarm::cli {
namespace {

// Repeats within a second of the first stop are the same request: `timeout`, and farm
// schedulers, signal the process and then its whole process group, so one stop often arrives
// twice.
std::atomic<int> g_stop_signal{0};
std::atomic<std::int64_t> g_first_stop_ns{0};
constexpr std::int64_t kRepeatedStopNs = 1'000'000'000;

// Woken by the first stop signal (sem_post is async-signal-safe).
sem_t g_stop_requested;

void onStopSignal(int signal_number) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe, unlike std::chrono's clocks
  const std::int64_t now_ns = std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
  std::int64_t unset = 0;
  if (g_first_stop_ns.compare_exchange_strong(unset, now_ns)) {
    g_stop_signal = signal_number;
    sem_post(&g_stop_requested);
  } else if (now_ns - unset >= kRepeatedStopNs) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

const char* signalName(int signal_number) {
  return signal_number == SIGINT ? "SIGINT" : signal_number == SIGHUP ? "SIGHUP" : "SIGTERM";
}

// A clean stop waits for the frames in flight; a program build or a frame that takes longer
// than kStopDeadline would hold it for as long (a kernel build: half a minute). Past it, the
// process ends there, its temporaries removed: frames already written stay whole.
constexpr auto kStopDeadline = std::chrono::seconds(1);

void endAfterDeadline() {
  while (sem_wait(&g_stop_requested) != 0) {
  }
  std::this_thread::sleep_for(kStopDeadline);
  removeLiveTemporaries();
  std::fprintf(stderr, "ERROR: stopped by %s: ended %lld s later, in a build or a frame\n",
               signalName(stopSignal()), static_cast<long long>(kStopDeadline.count()));
  std::fflush(nullptr);  // the log's last Saved: lines too
  std::_Exit(128 + stopSignal());
}

}  // namespace

void catchStopSignals() {
  sem_init(&g_stop_requested, 0, 0);
  std::thread(endAfterDeadline).detach();
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGHUP, onStopSignal);  // a closed terminal or ssh session: stop as cleanly
}

int stopSignal() { return g_stop_signal.load(); }

int reportStop(std::size_t rendered, std::size_t total) {
  std::fprintf(stderr, "ERROR: stopped by %s: %zu of %zu frames rendered\n",
               signalName(stopSignal()), rendered, total);
  return 128 + stopSignal();
}

}  // namespace noisefarm::cli
