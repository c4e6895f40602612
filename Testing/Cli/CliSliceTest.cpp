// tumorvis slice: a marker at the patient's left-anterior-superior lands where the
// radiological convention puts it, the JSON's corners agree with the image, the overlay is
// drawn in the overlap colours, and bad numbers exit 2 with one line before any work.
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"
#include "IO/PngIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;
const glm::dvec3 kMarker(8, -8, 6); // LPS: patient left, anterior, superior

/// A 1 mm volume centred on the world origin, stored with NIfTI's usual x/y flip, with a
/// bright ball at kMarker; and a tumor index with T1 (bit 0) in the same ball.
void writeScene(const test::TempFolder& folder) {
  const glm::dmat3 flip(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  Geometry g = test::makeGeometry(31, 31, 21, {1, 1, 1}, {0, 0, 0}, flip);
  g.origin = -(flip * glm::dvec3(15, 15, 10));
  auto inBall = [&](std::size_t i, std::size_t j, std::size_t k) {
    return glm::length(g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - kMarker) < 2.5;
  };
  writeNifti(test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) { return inBall(i, j, k) ? 500.f : 100.f; }),
             folder / "t1.nii.gz");
  ImageU8 index(g, 0);
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) index.at(i, j, k) = inBall(i, j, k) ? 1 : 0;
  writeNifti(index, folder / "index.nii.gz");
}

const std::uint8_t* pixel(const RgbImage& image, int u, int v) {
  return &image.rgb[(std::size_t(v) * std::size_t(image.width) + std::size_t(u)) * 3];
}

} // namespace

TEST(CliSlice, A_left_anterior_superior_marker_lands_right_top_in_axial_and_coronal_and_the_json_corners_agree) {
  test::TempFolder folder;
  writeScene(folder);
  const std::string position = " --position 8,-8,6";
  for (const std::string plane : {"axial", "coronal"}) {
    const std::string png = folder / (plane + ".png");
    const auto r = test::runCommand(kTumorvis + " slice --volume " + folder / "t1.nii.gz" + " --plane " + plane + position +
                                    " --window 400,300 --no-annotations --json -o " + png);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const RgbImage image = readPng(png);
    ASSERT_EQ(image.width, j["width"].get<int>());
    ASSERT_EQ(image.height, j["height"].get<int>());
    EXPECT_DOUBLE_EQ(j["pixel_spacing_mm"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["value_range"][0].get<double>(), 100);
    EXPECT_DOUBLE_EQ(j["value_range"][1].get<double>(), 500);
    // Radiological: the image's left edge is the patient's right (smallest LPS x), the top is
    // anterior (axial: smallest y) or superior (coronal: largest z).
    const auto tl = j["corners_lps"]["top_left"], br = j["corners_lps"]["bottom_right"];
    EXPECT_DOUBLE_EQ(tl[0].get<double>(), -15.5);
    EXPECT_DOUBLE_EQ(br[0].get<double>(), 15.5);
    if (plane == "axial") EXPECT_LT(tl[1].get<double>(), br[1].get<double>());
    else EXPECT_GT(tl[2].get<double>(), br[2].get<double>());
    // The marker: white (window 100..500 -> 500 is white) at the pixel the corners predict.
    const double u = (kMarker.x - tl[0].get<double>()) - 0.5;
    const double v = plane == "axial" ? (kMarker.y - tl[1].get<double>()) - 0.5 : (tl[2].get<double>() - kMarker.z) - 0.5;
    EXPECT_GT(u, image.width / 2);  // right
    EXPECT_LT(v, image.height / 2); // top
    EXPECT_EQ(pixel(image, int(u), int(v))[0], 255);
    EXPECT_EQ(pixel(image, image.width - 1 - int(u), int(v))[0], 0); // the mirror side is the background's black
  }
  // The overlay in the T1 colour (red) over the marker; annotations change the image but not the marker.
  const std::string png = folder / "overlay.png";
  const auto r = test::runCommand(kTumorvis + " slice --volume " + folder / "t1.nii.gz" + " --overlay " + folder / "index.nii.gz" +
                                  position + " --window 400,300 -o " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("S 6.0 MM"), std::string::npos) << r.out;
  const RgbImage image = readPng(png);
  const std::uint8_t* at = pixel(image, 23, 7); // (8 + 15.5 - 0.5, -8 + 15.5 - 0.5)
  EXPECT_EQ(at[0], 255);
  EXPECT_LT(at[1], 200); // white mixed with red: less green and blue
  EXPECT_EQ(at[1], at[2]);
}

TEST(CliSlice, Bad_numbers_and_a_plane_outside_the_volume_exit_2_with_one_line_and_write_nothing) {
  test::TempFolder folder;
  writeScene(folder);
  const std::string base = kTumorvis + " slice --volume " + folder / "t1.nii.gz" + " -o " + folder / "out.png";
  for (const std::string& bad : std::vector<std::string>{" --position nan,0,0", " --position 0,0", " --position 0,0,99", " --window 0,10", " --window inf,1",
                                " --size 5", " --size 20.5", " --plane oblique", " --timepoint 3", " --fuse-opacity 0.5",
                                " --fuse " + folder / "t1.nii.gz" + " --fuse-opacity 1.5", " --fuse " + folder / "t1.nii.gz" + " --fuse-window -1,2",
                                " --preset lung", " --preset brain --window 10,5", " --contours", " --overlay " + folder / "index.nii.gz" + " --change-mask CT",
                                " --overlay " + folder / "index.nii.gz" + " --opacity nan", " --preset pet-suv"}) {
    const auto r = test::runCommand(base + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(test::lineCount(r.err), 1u) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(folder / "out.png")) << bad;
  }
  // An output path that is a folder is refused before the volume is even read.
  const auto r = test::runCommand(kTumorvis + " slice --volume " + folder / "missing.nii.gz" + " -o " + folder.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(folder.path()), std::string::npos) << r.err;
  // --size sets the longer side.
  const auto sized = test::runCommand(base + " --plane coronal --size 64 --json");
  ASSERT_EQ(sized.status, 0) << sized.err;
  EXPECT_EQ(nlohmann::json::parse(sized.out)["width"].get<int>(), 64);
}

TEST(CliSlice, Fuse_draws_the_PET_over_the_T1_as_the_analytic_blend_and_the_json_states_the_fusion_and_the_window_source) {
  test::TempFolder folder;
  writeScene(folder);
  // A PET on the T1's grid whose value rises along LPS x: 0.2 per mm from 3 at the centre.
  const ImageF t1 = readNiftiFloat(folder / "t1.nii.gz");
  ImageF pet(t1.geometry);
  for (std::size_t k = 0; k < pet.geometry.size[2]; ++k)
    for (std::size_t j = 0; j < pet.geometry.size[1]; ++j)
      for (std::size_t i = 0; i < pet.geometry.size[0]; ++i)
        pet.at(i, j, k) = float(3 + 0.2 * pet.geometry.indexToWorld(glm::dvec3(double(i), double(j), double(k))).x);
  writeNifti(pet, folder / "pet.nii.gz");
  const std::string png = folder / "fused.png";
  const auto r = test::runCommand(kTumorvis + " slice --volume " + folder / "t1.nii.gz" + " --fuse " + folder / "pet.nii.gz" +
                                  " --fuse-window 6,3 --fuse-opacity 0.3 --position 0,0,-6 --window 800,0 --no-annotations --json -o " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["window"]["source"], "option");
  EXPECT_DOUBLE_EQ(j["fusion"]["opacity"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j["fusion"]["window"]["width"].get<double>(), 6);
  const RgbImage image = readPng(png);
  // Axial plane S = -6 misses the ball: the T1 is 100 everywhere, grey 100 / 800 + 0.5.
  const double grey = 100.0 / 800 + 0.5;
  const double left = j["first_pixel_centre_lps"][0].get<double>();
  for (int u : {3, 15, 27}) {
    const double t = (3 + 0.2 * (left + u)) / 6; // fusion window 0..6
    const double hot[3] = {std::clamp(3 * t, 0.0, 1.0), std::clamp(3 * t - 1, 0.0, 1.0), std::clamp(3 * t - 2, 0.0, 1.0)};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixel(image, u, 10)[c], (0.7 * grey + 0.3 * hot[c]) * 255, 1.0) << u << " " << c;
  }
  // Without --window the value range is the window; a preset names itself.
  const auto preset = test::runCommand(kTumorvis + " slice --volume " + folder / "t1.nii.gz" + " --preset brain --json -o " + png);
  ASSERT_EQ(preset.status, 0) << preset.err;
  EXPECT_EQ(nlohmann::json::parse(preset.out)["window"]["source"], "preset brain");
}

TEST(CliRender, Brain_mask_draws_only_the_masked_voxels_and_a_mask_on_another_grid_or_empty_exits_2) {
  test::TempFolder folder;
  writeScene(folder);
  const ImageF t1 = readNiftiFloat(folder / "t1.nii.gz");
  ImageU8 all(t1.geometry, 1), none(t1.geometry, 0), half(t1.geometry, 0);
  for (std::size_t k = 0; k < half.geometry.size[2] / 2; ++k)
    for (std::size_t j = 0; j < half.geometry.size[1]; ++j)
      for (std::size_t i = 0; i < half.geometry.size[0]; ++i) half.at(i, j, k) = 1;
  writeNifti(all, folder / "all.nii.gz");
  writeNifti(none, folder / "none.nii.gz");
  writeNifti(half, folder / "half.nii.gz");
  writeNifti(ImageU8(test::makeGeometry(8, 8, 8), 1), folder / "other.nii.gz");
  const std::string base = kTumorvis + " render --volume " + folder / "t1.nii.gz" + " --tf t1-skin --size 64x64 --view 0,0";
  ASSERT_EQ(test::runCommand(base + " -o " + folder / "plain.png").status, 0);
  const auto r = test::runCommand(base + " --brain-mask " + folder / "all.nii.gz" + " -o " + folder / "all.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readPng(folder / "all.png").rgb, readPng(folder / "plain.png").rgb); // a mask of everything changes nothing
  ASSERT_EQ(test::runCommand(base + " --brain-mask " + folder / "half.nii.gz" + " -o " + folder / "half.png").status, 0);
  // Seen from the front (superior up), the inferior half only: the image's top rows are empty.
  const RgbImage plain = readPng(folder / "plain.png"), halfImage = readPng(folder / "half.png");
  int plainTop = 0, halfTop = 0;
  for (int v = 0; v < 24; ++v)
    for (int u = 0; u < 64; ++u) plainTop += pixel(plain, u, v)[0] > 0, halfTop += pixel(halfImage, u, v)[0] > 0;
  EXPECT_GT(plainTop, 100);
  EXPECT_EQ(halfTop, 0);
  for (const std::string bad : {"none.nii.gz", "other.nii.gz", "missing.nii.gz"}) {
    const auto refused = test::runCommand(base + " --brain-mask " + folder / bad + " -o " + folder / "bad.png");
    EXPECT_EQ(refused.status, 2) << bad << ": " << refused.err;
    EXPECT_EQ(test::lineCount(refused.err), 1u) << refused.err;
    EXPECT_NE(refused.err.find(bad), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(folder / "bad.png"));
  }
}
