// `tumorvis render --model sh-materials --probe FILE`: a lat-long .png or .hdr lights the
// model; a bad probe exits 2 with one line naming the file and the cause, writing nothing.
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"
#include "IO/PngIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

class CliProbe : public ::testing::Test {
protected:
  void SetUp() override {
    ImageF v(test::makeGeometry(16, 16, 16), 0.f);
    for (std::size_t k = 0; k < 16; ++k)
      for (std::size_t j = 0; j < 16; ++j)
        for (std::size_t i = 0; i < 16; ++i) v.at(i, j, k) = std::hypot(i - 7.5, j - 7.5, k - 7.5) < 6 ? 200.f : 0.f;
    writeNifti(v, volume);
    std::ofstream(tf) << R"({"color": [[0, 0.9, 0.9, 0.9]], "opacity": [[0, 0], [100, 0], [150, 1]]})";
  }
  test::CommandResult render(const std::string& probe, const std::string& model = "sh-materials") const {
    return test::runCommand("env -u DISPLAY timeout -s KILL 60 " + kTumorvis + " render --volume " + volume + " --tf " + tf + " --size 24x24 --model " +
                            model + " --probe " + probe + " -o " + out);
  }
  /// An 8-bit lat-long PNG of one colour.
  void writeProbe(const std::string& path, int width, int height, std::uint8_t grey) const {
    writePng({width, height, std::vector<std::uint8_t>(std::size_t(width * height * 3), grey)}, path);
  }
  test::TempFolder folder;
  const std::string volume = folder / "ball.nii.gz", tf = folder / "tf.json", out = folder / "out.png";
};

} // namespace

TEST_F(CliProbe, A_bad_probe_exits_2_with_one_line_naming_the_file_and_the_cause) {
  std::ofstream(folder / "notes.png") << "not an image\n";
  writeProbe(folder / "square.png", 16, 16, 200);
  // A Radiance header whose pixel data stops after one row of a 16 x 8 image.
  std::string cut = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n" + std::string(16 * 4, '\x80');
  std::ofstream(folder / "cut.hdr", std::ios::binary) << cut;
  std::ofstream(folder / "text.hdr") << "hello\n";
  const std::pair<std::string, std::string> cases[] = {
      {folder / "missing.hdr", "no such light probe file"},
      {folder / "notes.png", "not a PNG"},
      {folder / "square.png", "twice as wide as high"},
      {folder / "cut.hdr", "pixel data ends at row 1"},
      {folder / "text.hdr", "not a Radiance .hdr image"},
  };
  for (const auto& [probe, cause] : cases) {
    SCOPED_TRACE(probe);
    const test::CommandResult r = render(probe);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(probe), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cause), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  writeProbe(folder / "grey.png", 16, 8, 200);
  const test::CommandResult other = render(folder / "grey.png", "phong");
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_NE(other.err.find("--probe"), std::string::npos) << other.err;
}

TEST_F(CliProbe, A_uniform_probe_scales_the_image_by_its_radiance_from_hdr_and_png_alike) {
  // Radiance 0.25 everywhere (RGBE 128, 128, 128 at exponent 127) and 1 everywhere (PNG 255):
  // with a uniform Li the model's [integral of M Li] scales with it and [Lmi Li] / [Li] does not.
  std::string hdr = "#?RADIANCE\n\n-Y 8 +X 16\n";
  for (int p = 0; p < 16 * 8; ++p) hdr += std::string("\x80\x80\x80\x7f", 4);
  std::ofstream(folder / "quarter.hdr", std::ios::binary) << hdr;
  writeProbe(folder / "one.png", 16, 8, 255);
  double sum[2] = {0, 0};
  int n = 0;
  for (const std::string& probe : {folder / "quarter.hdr", folder / "one.png"}) {
    const test::CommandResult r = render(probe);
    ASSERT_EQ(r.status, 0) << r.err;
    for (std::uint8_t v : readPng(out).rgb) {
      const double s = v / 255.0;
      sum[n] += s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    }
    fs::remove(out);
    ++n;
  }
  ASSERT_GT(sum[0], 1.0) << "the ball is drawn";
  EXPECT_NEAR(sum[1] / sum[0], 4.0, 0.15); // 8-bit rounding of the dim image
}
