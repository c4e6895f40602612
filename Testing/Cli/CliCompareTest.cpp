// tumorvis compare on the sample study with no X server and no DISPLAY: every view is
// written, the ellipsoid diagram (CPU-rendered) among them, with content and the lens ring.
#include "Fixtures/SampleStudyCache.h"
#include "Fixtures/TestFixtures.h"

#include "IO/PngIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace tv;

namespace {
const std::string kTumorvis = TUMORVIS_EXECUTABLE;
}

TEST(CliCompare, Writes_the_ellipsoid_diagram_with_its_lens_ring_without_any_display) {
  test::TempFolder folder;
  const std::string study = folder / "study";
  if (!test::copyCachedSampleStudy(study)) {
    ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + study).status, 0);
  }
  const auto run = test::runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + kTumorvis + " compare --study " + study + " --transforms " +
                                    study + "/truth --size 128 -o " + folder / "c-" + " --json");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* view : {"tcv", "tic", "axial", "coronal", "sagittal", "ellipsoids"})
    EXPECT_TRUE(std::filesystem::exists(folder / (std::string("c-") + view + ".png"))) << view;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_GT(report["frame_ms"]["ellipsoids"]["idle"].get<double>(), 0.0);
  const RgbImage image = readPng(folder / "c-ellipsoids.png");
  ASSERT_EQ(image.width, 128);
  std::size_t lit = 0, ring = 0;
  for (std::size_t n = 0; n + 2 < image.rgb.size(); n += 3) {
    const int r = image.rgb[n], g = image.rgb[n + 1], b = image.rgb[n + 2];
    lit += r + g + b > 60;
    ring += r == 255 && g == 0 && b == 0; // the ring's pure red; shaded surfaces always have some specular
  }
  EXPECT_GT(lit, std::size_t(128 * 128 / 10)) << "the sample study's ellipsoids fill part of the view";
  // The lens ring's circumference, 3 px wide, about 2 pi r with r a few tens of pixels.
  EXPECT_GT(ring, std::size_t(100));
}
