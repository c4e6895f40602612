// tumorvis compare's change closeup on the sample study (issue 15): PREFIXchange.png and the
// "change" object of its JSON, checked against the sample's ground truth (truth.json's
// designed changes and the true tumor index), with no display.
#include "Fixtures/SampleStudyCache.h"
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"
#include "IO/PngIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace tv;

namespace {
const std::string kTumorvis = TUMORVIS_EXECUTABLE;
} // namespace

TEST(CliCompareChange, Compare_writes_the_change_closeup_of_the_mask_that_changed_most_and_its_change_json) {
  test::TempFolder folder;
  const std::string study = folder / "study";
  if (!test::copyCachedSampleStudy(study)) {
    ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + study).status, 0);
  }
  // The truth: which mask's voxels differ most between the time points in the true index,
  // and the designed growth and shrinkage balls of that mask.
  const ImageU8 index = readNiftiMask(study + "/truth/index_reference.nii.gz");
  const char* names[3] = {"T1", "T2", "PET"};
  std::size_t most = 0;
  std::string expected;
  for (int m = 0; m < 3; ++m) {
    std::size_t differing = 0;
    for (std::uint8_t v : index.voxels) differing += bool(v & (1 << m)) != bool(v & (8 << m));
    if (differing > most) most = differing, expected = names[m];
  }
  nlohmann::json truth;
  std::ifstream(study + "/truth.json") >> truth;
  bool grows = false, shrinks = false;
  double largestRadius = 0;
  for (const auto& c : truth["changes"])
    if (c["mask"] == expected) {
      (c["kind"] == "growth" ? grows : shrinks) = true;
      largestRadius = std::max(largestRadius, c["radius_mm"].get<double>());
    }
  ASSERT_TRUE(grows || shrinks);

  const auto r = test::runCommand("env -u DISPLAY " + kTumorvis + " compare --study " + study + " --transforms " + study +
                                  "/truth --size 96 --json -o " + (folder / "c-"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  const auto& change = report["change"];
  EXPECT_EQ(change["region"], expected);
  EXPECT_EQ(change["from_timepoint"], 1);
  EXPECT_EQ(change["to_timepoint"], 2);
  EXPECT_EQ(change["growth_voxels"].get<std::size_t>() > 0, grows);
  EXPECT_EQ(change["shrink_voxels"].get<std::size_t>() > 0, shrinks);
  // A ball of radius r added to (or cut from) a shape moves its surface by at most 2r; a
  // voxel diagonal of slack for the voxelised surfaces.
  const double diagonal = glm::length(index.geometry.spacing);
  EXPECT_GT(change["max_mm"].get<double>(), diagonal);
  EXPECT_LE(change["max_mm"].get<double>(), 2 * largestRadius + diagonal);
  EXPECT_GT(change["median_mm"].get<double>(), 0.0);
  EXPECT_LE(change["median_mm"].get<double>(), change["max_mm"].get<double>());
  EXPECT_GT(report["frame_ms"]["change"]["idle"].get<double>(), 0.0);
  const RgbImage png = readPng(folder / "c-change.png");
  EXPECT_EQ(png.width, 96);
  EXPECT_EQ(png.height, 96);
  std::size_t lit = 0;
  for (std::uint8_t v : png.rgb) lit += v > 40;
  EXPECT_GT(lit, 300u) << "the surface is drawn";

  // Another region on request; a wrong one is refused before anything is loaded or written.
  const auto pet = test::runCommand(kTumorvis + " compare --study " + study + " --transforms " + study +
                                    "/truth --size 64 --change-region PET --json -o " + (folder / "p-"));
  ASSERT_EQ(pet.status, 0) << pet.err;
  EXPECT_EQ(nlohmann::json::parse(pet.out)["change"]["region"], "PET");
  const auto bad = test::runCommand(kTumorvis + " compare --study " + study + " --change-region T3 -o " + (folder / "b-"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--change-region"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "b-change.png"));
}
