// The sample study against its design: what the generator promises in truth.json must be
// visible in the DICOM and NIfTI files it wrote.
#include "Fixtures/SampleStudyFixture.h"
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Core/RigidTransform.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/DicomVolumeReader.h"
#include "IO/NiftiIO.h"
#include "IO/PetSuv.h"
#include "SampleStudyGenerator.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace tv;
using nlohmann::json;

namespace {

json readJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

RigidTransform transformOf(const json& j) {
  RigidTransform t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.rotation[c][r] = j["matrix"][std::size_t(r * 3 + c)].get<double>();
    t.translation[r] = j["translation"][std::size_t(r)].get<double>();
  }
  return t;
}

/// Centroid (world mm) of the voxels where `inside(n, world)` holds, mapped through `map`.
template <typename Image, typename Inside>
glm::dvec3 centroid(const Image& image, Inside inside, const RigidTransform& map = RigidTransform{}) {
  glm::dvec3 sum(0.0);
  double count = 0;
  const Geometry& g = image.geometry;
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i)
        if (const glm::dvec3 w = g.indexToWorld(glm::dvec3(i, j, k)); inside(image.index(i, j, k), w)) {
          sum += map.apply(w);
          count += 1;
        }
  return count > 0 ? sum / count : glm::dvec3(1e9);
}

class SampleStudy : public test::SampleStudyFixture {};

} // namespace

TEST_F(SampleStudy, Every_series_of_the_manifest_loads_with_the_grid_of_its_mask) {
  const json manifest = readJson(root() + "/study.json");
  ASSERT_EQ(manifest["timepoints"].size(), 2u);
  std::set<std::string> studies;
  for (const json& tp : manifest["timepoints"]) {
    for (const char* name : {"T1", "T2", "PET"}) {
      const json& s = tp["series"][name];
      const DicomScanResult scan = scanDicom(root() + "/" + s["folder"].get<std::string>());
      ASSERT_EQ(scan.series.size(), 1u) << name;
      const DicomSeries& series = scan.series[0];
      EXPECT_EQ(series.uid, s["uid"].get<std::string>());
      EXPECT_EQ(series.modality, s["modality"].get<std::string>());
      EXPECT_TRUE(series.warnings.empty()) << series.warnings.front();
      const Geometry maskGrid = readNiftiGeometry(root() + "/" + s["mask"].get<std::string>());
      EXPECT_TRUE(series.geometry.sameGrid(maskGrid, 1e-4)) << name;
      studies.insert(series.studyInstanceUid);
    }
  }
  EXPECT_EQ(studies.size(), 2u); // one DICOM study per time point
}

TEST_F(SampleStudy, The_baseline_T1_is_the_Colin27_brain_voxel_for_voxel) {
  const ImageF ch2 = readNiftiFloat(TUMORVIS_CH2_PATH);
  const ImageF t1 = readDicomVolume(scanDicom(root() + "/tp1/T1").series.at(0));
  EXPECT_TRUE(t1.geometry.sameGrid(ch2.geometry, 1e-4));
  EXPECT_EQ(t1.voxels, ch2.voxels);
}

TEST_F(SampleStudy, The_brain_mask_is_ch2bets_brain_on_the_reference_T1_grid_and_the_MR_series_carry_a_display_window) {
  const json manifest = readJson(root() + "/study.json");
  ASSERT_EQ(manifest["brain_mask"], "masks/tp1_brain.nii.gz");
  const DicomSeries t1 = scanDicom(root() + "/tp1/T1").series.at(0);
  const ImageU8 brain = readNiftiMask(root() + "/masks/tp1_brain.nii.gz");
  EXPECT_TRUE(brain.geometry.sameGrid(t1.geometry, 1e-3));
  // The baseline T1 is Colin27 voxel for voxel, so the mask is ch2bet's non-zero voxels exactly.
  const ImageF bet = readNiftiFloat(TUMORVIS_CH2BET_PATH);
  std::size_t expected = 0, got = 0, disagree = 0;
  for (std::size_t n = 0; n < bet.voxels.size(); ++n) {
    expected += bet.voxels[n] > 0;
    got += brain.voxels[n] != 0;
    disagree += (bet.voxels[n] > 0) != (brain.voxels[n] != 0);
  }
  EXPECT_GT(expected, 1000000u); // about 1.1 L of brain at 1 mm
  EXPECT_EQ(got, expected);
  EXPECT_EQ(disagree, 0u);
  // The DICOM window the 2D views start with.
  ASSERT_TRUE(t1.windowCenter && t1.windowWidth);
  EXPECT_GT(*t1.windowWidth, 10);
  EXPECT_TRUE(scanDicom(root() + "/tp1/T2").series.at(0).windowWidth.has_value());
  EXPECT_FALSE(scanDicom(root() + "/tp1/PET").series.at(0).windowWidth.has_value());
}

TEST_F(SampleStudy, The_follow_up_T1_is_the_same_head_moved_by_the_true_transform) {
  const json truth = readJson(root() + "/truth.json");
  const RigidTransform motion = transformOf(truth["timepoints"][1]["transforms"]["T1"]["from_reference"]);
  const ImageF ch2 = readNiftiFloat(TUMORVIS_CH2_PATH);
  const ImageF t1 = readDicomVolume(scanDicom(root() + "/tp2/T1").series.at(0));
  // Bright tissue inside a central box of the head (so none of it leaves the field of view),
  // found in each image on its own: the follow-up's must be the baseline's moved.
  const glm::dvec3 lo = ch2.geometry.indexToWorld(glm::dvec3(30, 30, 30)), hi = ch2.geometry.indexToWorld(glm::dvec3(150, 186, 150));
  auto inBox = [&](const glm::dvec3& p) { return glm::all(glm::lessThan(glm::min(lo, hi), p)) && glm::all(glm::lessThan(p, glm::max(lo, hi))); };
  const RigidTransform back = motion.inverse();
  const glm::dvec3 baseline = centroid(ch2, [&](std::size_t n, const glm::dvec3& p) { return ch2.voxels[n] > 60.0f && inBox(p); });
  const glm::dvec3 seen = centroid(t1, [&](std::size_t n, const glm::dvec3& q) { return t1.voxels[n] > 60.0f && inBox(back.apply(q)); });
  EXPECT_LT(glm::length(seen - motion.apply(baseline)), 0.1);
  EXPECT_GT(glm::length(seen - baseline), 2.0); // the motion is real
}

TEST_F(SampleStudy, Each_mask_maps_back_onto_its_bits_of_the_true_index) {
  const json truth = readJson(root() + "/truth.json");
  const json manifest = readJson(root() + "/study.json");
  const ImageU8 index = readNiftiMask(root() + "/" + truth["index_file"].get<std::string>());
  const char* names[] = {"T1", "T2", "PET"};
  for (int tp = 0; tp < 2; ++tp)
    for (int m = 0; m < 3; ++m) {
      const json& s = manifest["timepoints"][std::size_t(tp)]["series"][names[m]];
      const ImageU8 mask = readNiftiMask(root() + "/" + s["mask"].get<std::string>());
      const RigidTransform toReference =
          transformOf(truth["timepoints"][std::size_t(tp)]["transforms"][names[m]]["from_reference"]).inverse();
      const glm::dvec3 fromMask = centroid(mask, [&](std::size_t n, const glm::dvec3&) { return mask.voxels[n] != 0; }, toReference);
      const int bit = m + 3 * tp;
      const glm::dvec3 fromIndex = centroid(index, [&](std::size_t n, const glm::dvec3&) { return (index.voxels[n] >> bit) & 1; });
      EXPECT_LT(glm::length(fromMask - fromIndex), m == 2 ? 1.0 : 0.5) << names[m] << " tp" << tp + 1;
    }
}

TEST_F(SampleStudy, Truth_region_sizes_agree_with_the_index_file_and_cover_every_overlap) {
  const json truth = readJson(root() + "/truth.json");
  const ImageU8 index = readNiftiMask(root() + "/" + truth["index_file"].get<std::string>());
  const char* regionNames[] = {"", "T1", "T2", "T1+T2", "PET", "T1+PET", "T2+PET", "T1+T2+PET"};
  for (int tp = 0; tp < 2; ++tp) {
    std::array<long, 8> counted{};
    for (std::uint8_t v : index.voxels) counted[(v >> (3 * tp)) & 7]++;
    const json& regions = truth["timepoints"][std::size_t(tp)]["regions"];
    for (int code = 1; code < 8; ++code) {
      EXPECT_GT(counted[std::size_t(code)], 0) << regionNames[code];
      EXPECT_EQ(regions[regionNames[code]]["voxels"].get<long>(), counted[std::size_t(code)]) << regionNames[code];
    }
    const json& masks = truth["timepoints"][std::size_t(tp)]["masks"];
    EXPECT_EQ(masks["PET"]["components"].get<int>(), 2);
    EXPECT_EQ(masks["T1"]["components"].get<int>(), 1);
  }
}

TEST_F(SampleStudy, Growth_and_shrinkage_happen_where_the_truth_says) {
  const json truth = readJson(root() + "/truth.json");
  const ImageU8 index = readNiftiMask(root() + "/" + truth["index_file"].get<std::string>());
  const std::map<std::string, int> bitOf = {{"T1", 0}, {"T2", 1}, {"PET", 2}};
  ASSERT_GE(truth["changes"].size(), 4u);
  for (const json& c : truth["changes"]) {
    const glm::dvec3 center(c["center"][0].get<double>(), c["center"][1].get<double>(), c["center"][2].get<double>());
    const glm::dvec3 ijk = glm::round(index.geometry.worldToIndex(center));
    const std::uint8_t v = index.at(std::size_t(ijk.x), std::size_t(ijk.y), std::size_t(ijk.z));
    const bool atFollowUp = (v >> (bitOf.at(c["mask"]) + 3)) & 1;
    EXPECT_EQ(atFollowUp, c["kind"] == "growth") << c.dump();
  }
  // Edema grew overall.
  EXPECT_GT(truth["timepoints"][1]["masks"]["T2"]["voxels"].get<long>(),
            truth["timepoints"][0]["masks"]["T2"]["voxels"].get<long>());
}

TEST_F(SampleStudy, PET_carries_the_tags_for_SUV_and_the_tumor_takes_up_FET) {
  const DicomSeries pet = scanDicom(root() + "/tp1/PET").series.at(0);
  ASSERT_TRUE(pet.pet.has_value());
  const SuvConversion suv = computeSuvBodyWeight(*pet.pet);
  ASSERT_TRUE(suv.available) << suv.reason;
  // 75 kg, 185 MBq F-18 (half-life 6586.2 s), scan 30 min after injection.
  const double expected = 75000.0 / (185e6 * std::pow(2.0, -1800.0 / 6586.2));
  EXPECT_NEAR(suv.factor, expected, expected * 1e-9);
  const ImageF bq = readDicomVolume(pet);
  const ImageU8 mask = readNiftiMask(root() + "/masks/tp1_PET.nii.gz");
  double tumor = 0, background = 0, nt = 0, nb = 0;
  for (std::size_t n = 0; n < bq.voxels.size(); ++n) {
    const double s = bq.voxels[n] * suv.factor;
    if (mask.voxels[n]) tumor += s, nt += 1;
    else if (s > 0.5) background += s, nb += 1;
  }
  EXPECT_GT(tumor / nt, 1.8 * background / nb);
  EXPECT_GT(background / nb, 0.6);
  EXPECT_LT(background / nb, 1.4);
}

TEST_F(SampleStudy, Generating_again_gives_identical_files) {
  test::TempFolder again;
  sample::generateSampleStudy(again / "study", {TUMORVIS_CH2_PATH});
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const char* file : {"truth.json", "study.json", "tp2/PET/PET_0040.dcm", "tp1/T2/T2_0050.dcm", "masks/tp2_T2.nii.gz"})
    EXPECT_TRUE(bytes(root() + "/" + file) == bytes(again / ("study/" + std::string(file)))) << file;
}

TEST(SampleStudyGeneration, A_cancelled_run_leaves_no_folder_and_no_partial_files) {
  test::TempFolder folder;
  test::CancelAfter cancel(4); // a few steps in: the first series is being written
  EXPECT_THROW(sample::generateSampleStudy(folder / "study", {TUMORVIS_CH2_PATH}, cancel), Cancelled);
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(SampleStudyGeneration, A_folder_that_is_not_a_sample_study_is_never_overwritten) {
  test::TempFolder folder;
  std::ofstream(folder / "precious.txt") << "patient data";
  EXPECT_THROW(sample::generateSampleStudy(folder.path(), {TUMORVIS_CH2_PATH}), InputError);
  EXPECT_TRUE(fs::exists(folder / "precious.txt"));
}
