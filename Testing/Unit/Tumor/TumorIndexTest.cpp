// Tumor index and overlap statistics: hand-built inputs with counts known by construction,
// and the sample study against its truth.json.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "Fixtures/SampleStudyFixture.h"
#include "Tumor/OverlapStatistics.h"
#include "Tumor/StudyTumorIndex.h"
#include "Tumor/TumorIndex.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>

using namespace tv;

TEST(OverlapStatistics, Region_sizes_and_Dice_of_a_hand_built_index_match_their_counts) {
  ImageU8 index(test::makeGeometry(10, 10, 10, {1, 2, 0.5}), 0);
  // 30 voxels T1 only, 20 T1+T2, 10 T1+T2+PET, 5 PET only at time point 1; 40 T2 at tp2.
  std::size_t n = 0;
  auto put = [&](int count, std::uint8_t value) {
    for (int c = 0; c < count; ++c) index.voxels[n++] = value;
  };
  put(30, 0b001);
  put(20, 0b011);
  put(10, 0b111);
  put(5, 0b100);
  put(40, 0b010000);
  const OverlapStatistics s = computeOverlapStatistics(index);
  const TimePointOverlap& t = s.timePoints[0];
  EXPECT_EQ(t.regions[1].voxels, 30);
  EXPECT_EQ(t.regions[3].voxels, 20);
  EXPECT_EQ(t.regions[7].voxels, 10);
  EXPECT_EQ(t.regions[4].voxels, 5);
  EXPECT_EQ(t.regions[2].voxels, 0);
  EXPECT_EQ(t.masks[0].voxels, 60);
  EXPECT_EQ(t.masks[1].voxels, 30);
  EXPECT_EQ(t.masks[2].voxels, 15);
  EXPECT_EQ(t.unionSize.voxels, 65);
  EXPECT_DOUBLE_EQ(t.regions[1].ml, 30 * 1.0 * 2.0 * 0.5 / 1000.0);
  EXPECT_DOUBLE_EQ(t.diceT1T2, 2.0 * 30 / (60 + 30));
  EXPECT_DOUBLE_EQ(t.diceT1Pet, 2.0 * 10 / (60 + 15));
  EXPECT_DOUBLE_EQ(s.diceBetweenTimePoints[1], 2.0 * 0 / (30 + 40));
  EXPECT_DOUBLE_EQ(s.diceBetweenTimePoints[2], 0.0); // 15 PET voxels at tp1, none at tp2
  EXPECT_EQ(s.timePoints[1].masks[1].voxels, 40);
}

TEST(OverlapStatistics, Empty_masks_give_zero_sizes_and_undefined_Dice) {
  const OverlapStatistics s = computeOverlapStatistics(ImageU8(test::makeGeometry(4, 4, 4), 0));
  EXPECT_EQ(s.timePoints[0].unionSize.voxels, 0);
  EXPECT_TRUE(std::isnan(s.timePoints[0].diceT1T2));
  EXPECT_TRUE(std::isnan(s.diceBetweenTimePoints[0]));
}

TEST(TumorIndex, Masks_land_in_their_bits_through_their_transforms_and_missing_ones_stay_zero) {
  const Geometry reference = test::makeGeometry(20, 20, 20);
  ImageU8 cube(test::makeGeometry(20, 20, 20), 0);
  cube.at(5, 5, 5) = 1;
  std::array<std::optional<TumorIndexMask>, kTumorIndexBits> masks;
  masks[0] = TumorIndexMask{cube, RigidTransform{}};
  RigidTransform shift;
  shift.translation = glm::dvec3(3, 0, 0); // reference point p is mask point p + 3 mm
  masks[4] = TumorIndexMask{cube, shift};  // T2 at time point 2
  const ImageU8 index = buildTumorIndex(reference, masks);
  EXPECT_EQ(index.at(5, 5, 5), 0b000001);
  EXPECT_EQ(index.at(2, 5, 5), 0b010000);
  std::size_t nonzero = 0;
  for (auto v : index.voxels) nonzero += v != 0;
  EXPECT_EQ(nonzero, 2u);
}

TEST(TumorIndex, A_mask_off_its_image_grid_is_refused) {
  const Geometry image = test::makeGeometry(10, 10, 10);
  Geometry shifted = image;
  shifted.origin.x += 0.5;
  EXPECT_NO_THROW(checkMaskMatchesImage(image, image, "m.nii.gz"));
  try {
    checkMaskMatchesImage(shifted, image, "m.nii.gz");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.nii.gz: mask grid is 0.5 mm away"), std::string::npos) << e.what();
  }
  Geometry smaller = image;
  smaller.size[2] = 9;
  EXPECT_THROW(checkMaskMatchesImage(smaller, image, "m.nii.gz"), InputError);
}

namespace {
class SampleStudyIndex : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    folder_ = new test::TempFolder();
    test::writeSampleStudy(*folder_ / "study");
    std::ifstream in(*folder_ / "study/truth.json");
    truth_ = new nlohmann::json(nlohmann::json::parse(in));
  }
  static void TearDownTestSuite() {
    delete folder_;
    delete truth_;
  }
  static std::string root() { return *folder_ / "study"; }
  static test::TempFolder* folder_;
  static nlohmann::json* truth_;
};
test::TempFolder* SampleStudyIndex::folder_ = nullptr;
nlohmann::json* SampleStudyIndex::truth_ = nullptr;
} // namespace

TEST_F(SampleStudyIndex, With_the_true_transforms_region_sizes_equal_the_truth_exactly) {
  StudyTumorIndexOptions options;
  options.transformsFolder = root() + "/truth";
  const StudyTumorIndex result = buildStudyTumorIndex(readStudyManifest(root()), options);
  const OverlapStatistics stats = computeOverlapStatistics(result.index);
  for (int tp = 0; tp < 2; ++tp)
    for (int code = 1; code < 8; ++code)
      EXPECT_EQ(stats.timePoints[std::size_t(tp)].regions[std::size_t(code)].voxels,
                (*truth_)["timepoints"][std::size_t(tp)]["regions"][overlapRegionName(code)]["voxels"].get<std::int64_t>())
          << "tp" << tp + 1 << " " << overlapRegionName(code);
}

TEST_F(SampleStudyIndex, With_registered_transforms_every_mask_has_Dice_at_least_0_95_against_the_truth) {
  const StudyTumorIndex result = buildStudyTumorIndex(readStudyManifest(root()));
  const ImageU8 truthIndex = readNiftiMask(root() + "/truth/index_reference.nii.gz");
  for (int bit = 0; bit < kTumorIndexBits; ++bit) {
    std::int64_t a = 0, b = 0, both = 0;
    for (std::size_t n = 0; n < truthIndex.voxels.size(); ++n) {
      const bool x = (result.index.voxels[n] >> bit) & 1, y = (truthIndex.voxels[n] >> bit) & 1;
      a += x;
      b += y;
      both += x && y;
    }
    const double d = dice(both, a, b);
    std::cout << "bit " << bit << " Dice vs truth " << d << "\n";
    EXPECT_GE(d, 0.95) << "bit " << bit;
  }
}

#include "Tumor/SurfaceChange.h"

TEST_F(SampleStudyIndex, Surface_change_grows_and_shrinks_where_the_generator_made_it) {
  const ImageU8 index = readNiftiMask(root() + "/truth/index_reference.nii.gz");
  const std::map<std::string, int> kindOf = {{"T1", 0}, {"T2", 1}, {"PET", 2}};
  std::map<int, SurfaceChange> changes;
  for (const auto& [name, kind] : kindOf) {
    ImageU8 before(index.geometry, 0), after(index.geometry, 0);
    for (std::size_t n = 0; n < index.voxels.size(); ++n) {
      before.voxels[n] = (index.voxels[n] >> tumorIndexBit(kind, 0)) & 1;
      after.voxels[n] = (index.voxels[n] >> tumorIndexBit(kind, 1)) & 1;
    }
    changes[kind] = computeSurfaceChange(before, after);
    EXPECT_TRUE(changes[kind].message.empty()) << changes[kind].message;
  }
  for (const auto& c : (*truth_)["changes"]) {
    const glm::dvec3 center(c["center"][0].get<double>(), c["center"][1].get<double>(), c["center"][2].get<double>());
    const double radius = c["radius_mm"].get<double>();
    std::size_t growth = 0, shrink = 0;
    for (const ChangeVector& v : changes[kindOf.at(c["mask"])].vectors)
      if (glm::length(v.position - center) <= radius + 2.0) (v.growth ? growth : shrink)++;
    ASSERT_GT(growth + shrink, 0u) << c.dump();
    const bool grew = c["kind"] == "growth";
    EXPECT_GT(grew ? growth : shrink, 2 * (grew ? shrink : growth)) << c.dump() << " growth " << growth << " shrink " << shrink;
  }
}
