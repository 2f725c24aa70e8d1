// SPDX-License-Identifier: Apache-2.0
// OpenColorIO through $OCIO: a small config the test writes (scene-linear Rec. 709, ACEScg by a
// matrix, CIE XYZ as the interchange role, an sRGB display with a Standard and a Raw view).
// Frames in output.colorspace are the matrix times the rendered colours, their chromaticities
// the colour space's primaries worked out here in double, previews go through the view, and
// names the config lacks are refused before any work. Skipped where the build has none.
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <fmt/format.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/png_reader.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

using Matrix3 = std::array<std::array<double, 3>, 3>;

// Rec. 709 to ACEScg (AP1, Bradford D65 to D60) and Rec. 709 to CIE XYZ (D65).
constexpr Matrix3 kToAcesCg = {
    {{0.6131, 0.3395, 0.0474}, {0.0702, 0.9164, 0.0134}, {0.0206, 0.1096, 0.8698}}};
constexpr Matrix3 kToXyz = {{{0.4124564, 0.3575761, 0.1804375},
                             {0.2126729, 0.7151522, 0.0721750},
                             {0.0193339, 0.1191920, 0.9503041}}};

std::string matrixText(const Matrix3& m) {
  return fmt::format("[{}, {}, {}, 0, {}, {}, {}, 0, {}, {}, {}, 0, 0, 0, 0, 1]", m[0][0], m[0][1],
                     m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
}

std::string configText() {
  return fmt::format(R"(ocio_profile_version: 2
roles:
  default: lin_rec709
  scene_linear: lin_rec709
  cie_xyz_d65_interchange: cie_xyz
displays:
  sRGB:
    - !<View> {{name: Standard, colorspace: srgb_display}}
    - !<View> {{name: Raw, colorspace: lin_rec709}}
colorspaces:
  - !<ColorSpace>
    name: lin_rec709
  - !<ColorSpace>
    name: acescg
    from_scene_reference: !<MatrixTransform> {{matrix: {}}}
  - !<ColorSpace>
    name: cie_xyz
    from_scene_reference: !<MatrixTransform> {{matrix: {}}}
  - !<ColorSpace>
    name: srgb_display
    from_scene_reference: !<ExponentWithLinearTransform> {{gamma: 2.4, offset: 0.055, direction: inverse}}
)",
                     matrixText(kToAcesCg), matrixText(kToXyz));
}

Matrix3 inverse(const Matrix3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Matrix3 r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // The cofactor of (j, i), by cyclic indices.
      const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
      r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
    }
  }
  return r;
}

std::array<double, 3> times(const Matrix3& m, const std::array<double, 3>& v) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

// A frame's RGBA as 32-bit floats, row by row (the library's readExr reads halves, for previews).
std::vector<float> readRgba(const std::filesystem::path& path, int& width) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  width = window.max.x - window.min.x + 1;
  const int height = window.max.y - window.min.y + 1;
  std::vector<float> rgba(static_cast<std::size_t>(width) * height * 4);
  Imf::FrameBuffer slices;
  const char* names[] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    slices.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgba.data() + c),
                                       4 * sizeof(float), 4 * sizeof(float) * width));
  }
  file.setFrameBuffer(slices);
  file.readPixels(window.min.y, window.max.y);
  return rgba;
}

class OcioFixture {
 public:
  OcioFixture() {
    std::ofstream(dir_.path() / "config.ocio") << configText();
    std::ofstream(dir_.path() / "job.toml")
        << "[output]\npath = \"a/n.####.exr\"\nwidth = 24\n"
           "height = 16\nframes = \"1\"\npixel = \"float\"\n"
           "[pattern]\ntype = \"fbm\"\nseed = 5\nramp = \"terrain\"\n";
  }
  const std::filesystem::path& path() const { return dir_.path(); }
  std::string ocio() const { return "OCIO=" + (dir_.path() / "config.ocio").string(); }
  // Renders job.toml into `folder` with `sets` ("table.key=value"), $OCIO set.
  test::CliResult render(const std::string& folder, const std::vector<std::string>& sets) const {
    std::vector<std::string> args = {"render",
                                     "--quiet",
                                     "job.toml",
                                     "--set",
                                     "output.path=" + folder + "/n.####.exr",
                                     "--set",
                                     "preview.mp4=false",
                                     "--set",
                                     "preview.gif=false"};
    for (const std::string& set : sets) {
      args.push_back("--set");
      args.push_back(set);
    }
    return test::runCli(args, "", dir_.path(), {ocio()});
  }

 private:
  test::TempDir dir_;
};

bool builtWithOcio() {
  return test::runCli({"--version"}).out.find("OpenColorIO none") == std::string::npos;
}

}  // namespace

TEST_CASE("output.colorspace writes the colours converted from scene_linear, with its primaries",
          "[color]") {
  if (!builtWithOcio()) {
    WARN("this build has no OpenColorIO: output.colorspace is refused instead (tested below)");
    return;
  }
  const OcioFixture fixture;
  const test::CliResult linear = fixture.render("linear", {});
  REQUIRE(linear.exit_code == 0);
  const test::CliResult aces = fixture.render("aces", {"output.colorspace=acescg"});
  INFO(aces.err);
  REQUIRE(aces.exit_code == 0);
  int width = 0;
  const std::vector<float> rendered = readRgba(fixture.path() / "linear/n.0001.exr", width);
  const std::vector<float> converted = readRgba(fixture.path() / "aces/n.0001.exr", width);
  REQUIRE(converted.size() == rendered.size());
  double largest = 0;
  for (std::size_t i = 0; i < rendered.size(); i += 4) {
    const float* in = &rendered[i];
    const float* out = &converted[i];
    const std::array<double, 3> expected = times(kToAcesCg, {in[0], in[1], in[2]});
    for (int c = 0; c < 3; ++c) {
      CHECK(out[c] == Approx(expected[c]).margin(1e-6).epsilon(1e-5));
      largest = std::max(largest, std::abs(expected[c] - in[c]));
    }
    CHECK(out[3] == in[3]);
  }
  CHECK(largest > 0.05);  // the conversion changed something: the check could fail

  Imf::InputFile file((fixture.path() / "aces/n.0001.exr").c_str());
  const Imf::Header& header = file.header();
  CHECK(header.typedAttribute<Imf::StringAttribute>("oiio:ColorSpace").value() == "acescg");
  REQUIRE(Imf::hasChromaticities(header));
  const Imf::Chromaticities& said = Imf::chromaticities(header);
  // The primaries and white of ACEScg as XYZ: Rec. 709's XYZ of ACEScg's unit colours.
  const Matrix3 from_aces = inverse(kToAcesCg);
  auto xy = [&](const std::array<double, 3>& rgb) {
    const std::array<double, 3> xyz = times(kToXyz, times(from_aces, rgb));
    const double sum = xyz[0] + xyz[1] + xyz[2];
    return Imath::V2d(xyz[0] / sum, xyz[1] / sum);
  };
  const std::array<std::pair<Imath::V2f, Imath::V2d>, 4> pairs = {{{said.red, xy({1, 0, 0})},
                                                                   {said.green, xy({0, 1, 0})},
                                                                   {said.blue, xy({0, 0, 1})},
                                                                   {said.white, xy({1, 1, 1})}}};
  for (const auto& [written, expected] : pairs) {
    CHECK(written.x == Approx(expected.x).margin(2e-4));
    CHECK(written.y == Approx(expected.y).margin(2e-4));
  }
  CHECK(said.red.x == Approx(0.713).margin(0.01));  // AP1's red, as published
}

TEST_CASE("preview.view shows previews through the config's view", "[color]") {
  if (!builtWithOcio()) return;
  const OcioFixture fixture;
  REQUIRE(fixture.render("builtin", {"preview.transfer=srgb"}).exit_code == 0);
  REQUIRE(fixture.render("standard", {"preview.view=Standard"}).exit_code == 0);
  REQUIRE(fixture.render("raw", {"preview.view=Raw", "preview.display=sRGB"}).exit_code == 0);
  REQUIRE(fixture.render("linear", {"preview.transfer=linear"}).exit_code == 0);
  const test::Png builtin = test::readPng(fixture.path() / "builtin/n.0001.png");
  const test::Png standard = test::readPng(fixture.path() / "standard/n.0001.png");
  const test::Png raw = test::readPng(fixture.path() / "raw/n.0001.png");
  const test::Png linear = test::readPng(fixture.path() / "linear/n.0001.png");
  REQUIRE(builtin.rgb.size() == standard.rgb.size());
  REQUIRE(builtin.rgb.size() == raw.rgb.size());
  int differing = 0;
  for (std::size_t i = 0; i < builtin.rgb.size(); ++i) {
    // The Standard view is the sRGB curve, the built-in one; Raw is none.
    CHECK(std::abs(builtin.rgb[i] - standard.rgb[i]) <= 1);
    CHECK(std::abs(linear.rgb[i] - raw.rgb[i]) <= 1);
    differing += std::abs(standard.rgb[i] - raw.rgb[i]) > 8;
  }
  CHECK(differing > static_cast<int>(builtin.rgb.size()) / 4);
}

TEST_CASE("colour spaces, displays and views the config lacks are refused before any work",
          "[color][validation]") {
  const OcioFixture fixture;
  if (!builtWithOcio()) {
    const test::CliResult refused = fixture.render("x", {"output.colorspace=acescg"});
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Contains("output.colorspace") && Contains("OpenColorIO"));
    return;
  }
  struct Case {
    std::string set, key, listed;
  };
  for (const Case& bad : {Case{"output.colorspace=rec2020", "output.colorspace", "acescg"},
                          Case{"preview.view=Filmic", "preview.view", "Standard | Raw"},
                          Case{"preview.display=P3", "preview.display", "sRGB"}}) {
    CAPTURE(bad.set);
    const test::CliResult refused = fixture.render("x", {bad.set});
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Contains(bad.key) && Contains(bad.listed));
    CHECK_FALSE(std::filesystem::exists(fixture.path() / "x"));
  }
  // A colour space without a config: $OCIO unset.
  const test::CliResult unset = test::runCli(
      {"validate", "job.toml", "--set", "output.colorspace=acescg"}, "", fixture.path(), {"OCIO="});
  CHECK(unset.exit_code == 2);
  CHECK_THAT(unset.err, Contains("output.colorspace") && Contains("$OCIO"));
  // A key in the job file is located at its line.
  std::ofstream(fixture.path() / "job.toml", std::ios::app) << "[preview]\nview = \"Filmic\"\n";
  const test::CliResult located =
      test::runCli({"validate", "job.toml"}, "", fixture.path(), {fixture.ocio()});
  CHECK(located.exit_code == 2);
  CHECK_THAT(located.err, Contains("job.toml:12") && Contains("preview.view"));
}
