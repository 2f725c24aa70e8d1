// SPDX-License-Identifier: Apache-2.0
// Uses the installed library as a user would: lists the devices and samples perlin noise at
// two points on the first, printing "version devices value value".
#include <noisefarm/device.h>
#include <noisefarm/pattern.h>
#include <noisefarm/renderer.h>
#include <noisefarm/version.h>

#include <cstdio>

int main() {
  const std::vector<noisefarm::DeviceInfo> devices = noisefarm::listDevices();
  if (devices.empty()) {
    std::printf("%s 0\n", noisefarm::kVersion);
    return 0;
  }
  const noisefarm::NoiseSpec spec = noisefarm::parseNoiseSpec("perlin", 3, 7, {});
  const std::vector<double> points = {0.25, 0.5, 0.75, 1.5, 2.5, 3.5};
  const std::vector<float> values =
      noisefarm::sampleNoise(noisefarm::openDevices().front(), spec, points);
  std::printf("%s %zu %.9g %.9g\n", noisefarm::kVersion, devices.size(), values[0], values[1]);
}
