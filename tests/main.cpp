// SPDX-License-Identifier: Apache-2.0
// The test runner: Catch2's session plus `--device ID`, the OpenCL device kernels are tested on.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "support/test_device.h"

int main(int argc, char* argv[]) {
  Catch::Session session;
  std::string device;
  using Catch::clara::Opt;
  session.cli(session.cli() |
              Opt(device, "id")["--device"]("OpenCL device to test (default: the first one)"));
  if (int status = session.applyCommandLine(argc, argv); status != 0) return status;
  noisefarm::test::setTestDeviceId(device);
  return session.run();
}
