# SPDX-License-Identifier: Apache-2.0
# Sourced by the tests written as shell scripts (tests/farm/, tests/faults/): how they end.
# CTest counts exit code 77 as skipped (SKIP_RETURN_CODE), so a test that cannot run here says
# why and is never reported as passed.

skip() {
  echo "SKIPPED: $*"
  exit 77
}

fail() {
  echo "FAILED: $*"
  exit 1
}
