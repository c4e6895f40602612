// The tumorvis command as a user runs it: exit codes, one-line errors, JSON on stdout.
#include "Fixtures/SampleStudyCache.h"
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

class Cli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    folder_ = new test::TempFolder();
    if (test::copyCachedSampleStudy(*folder_ / "study")) return;
    const auto r = test::runCommand(kTumorvis + " sample-data " + *folder_ / "study");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string study() { return *folder_ / "study"; }
  static test::TempFolder* folder_;
};
test::TempFolder* Cli::folder_ = nullptr;

} // namespace

TEST(CliErrors, Info_on_a_text_file_exits_2_with_one_line) {
  test::TempFolder folder;
  std::ofstream(folder / "notes.txt") << "not an image\nat all\n";
  const auto r = test::runCommand(kTumorvis + " info " + folder / "notes.txt");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(folder / "notes.txt"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliErrors, Unknown_commands_and_options_exit_2_and_help_and_version_exit_0) {
  EXPECT_EQ(test::runCommand(kTumorvis + " frobnicate").status, 2);
  EXPECT_EQ(test::runCommand(kTumorvis + " info --bogus x").status, 2);
  EXPECT_EQ(test::runCommand(kTumorvis).status, 2);
  const auto help = test::runCommand(kTumorvis + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("sample-data"), std::string::npos);
  const auto version = test::runCommand(kTumorvis + " --version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("tumorvis ", 0), 0u);
}

TEST_F(Cli, Info_json_describes_the_PET_series_with_LPS_geometry_and_SUV) {
  const auto r = test::runCommand(kTumorvis + " info " + study() + "/tp1/PET --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["series"].size(), 1u);
  const auto& s = j["series"][0];
  EXPECT_EQ(s["modality"], "PT");
  EXPECT_EQ(s["dimensions"], nlohmann::json({91, 109, 91}));
  EXPECT_EQ(s["spacing"], nlohmann::json({2.0, 2.0, 2.0}));
  ASSERT_EQ(s["direction"].size(), 9u);
  EXPECT_NEAR(s["direction"][0].get<double>(), -1.0, 1e-9); // LPS: i runs toward the patient's right
  EXPECT_TRUE(s["warnings"].empty());
  EXPECT_TRUE(s["suv"]["available"].get<bool>());
  EXPECT_GT(s["value_range"][1].get<double>(), s["value_range"][0].get<double>());
}

TEST_F(Cli, Info_on_a_time_point_folder_lists_its_three_series) {
  const auto r = test::runCommand(kTumorvis + " info " + study() + "/tp2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["series"].size(), 3u);
}

TEST_F(Cli, Convert_writes_the_T1_series_as_NIfTI_equal_to_ch2) {
  test::TempFolder out;
  const auto r = test::runCommand(kTumorvis + " convert " + study() + "/tp1/T1 -o " + out / "t1.nii.gz");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string storedType;
  readNiftiGeometry(out / "t1.nii.gz", &storedType);
  EXPECT_EQ(storedType, "short"); // integer MR values stay int16, losslessly
  const ImageF written = readNiftiFloat(out / "t1.nii.gz");
  const ImageF ch2 = readNiftiFloat(TUMORVIS_CH2_PATH);
  EXPECT_TRUE(written.geometry.sameGrid(ch2.geometry, 1e-4));
  EXPECT_EQ(written.voxels, ch2.voxels);
}

TEST_F(Cli, Convert_with_suv_scales_PET_by_the_SUV_factor) {
  test::TempFolder out;
  ASSERT_EQ(test::runCommand(kTumorvis + " convert " + study() + "/tp1/PET -o " + out / "bq.nii").status, 0);
  ASSERT_EQ(test::runCommand(kTumorvis + " convert " + study() + "/tp1/PET --suv -o " + out / "suv.nii").status, 0);
  const ImageF bq = readNiftiFloat(out / "bq.nii"), suv = readNiftiFloat(out / "suv.nii");
  const double factor = 75000.0 / (185e6 * std::pow(2.0, -1800.0 / 6586.2));
  for (std::size_t n = 0; n < bq.voxels.size(); n += 997) EXPECT_NEAR(suv.voxels[n], bq.voxels[n] * factor, 1e-4);
  const auto mr = test::runCommand(kTumorvis + " convert " + study() + "/tp1/T1 --suv -o " + out / "x.nii");
  EXPECT_EQ(mr.status, 2);
  EXPECT_FALSE(fs::exists(out / "x.nii"));
}

TEST_F(Cli, Convert_into_a_missing_folder_exits_2_and_writes_nothing) {
  const auto r = test::runCommand(kTumorvis + " convert " + study() + "/tp1/T1 -o /nonexistent/out.nii.gz");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
}

TEST_F(Cli, Index_with_the_true_transforms_and_stats_json_reproduce_the_truth_regions) {
  test::TempFolder out;
  const auto index = test::runCommand(kTumorvis + " index --study " + study() + " --transforms " + study() + "/truth -o " +
                                      out / "index.nii.gz");
  ASSERT_EQ(index.status, 0) << index.err;
  const auto stats = test::runCommand(kTumorvis + " stats " + out / "index.nii.gz --json");
  ASSERT_EQ(stats.status, 0) << stats.err;
  const auto j = nlohmann::json::parse(stats.out);
  std::ifstream in(study() + "/truth.json");
  const auto truth = nlohmann::json::parse(in);
  for (std::size_t tp = 0; tp < 2; ++tp)
    for (const auto& [name, region] : truth["timepoints"][tp]["regions"].items())
      EXPECT_EQ(j["timepoints"][tp]["regions"][name]["voxels"], region["voxels"]) << name;
}

TEST(CliEllipsoids, A_box_mask_gives_one_component_with_the_closed_form_semi_axes) {
  test::TempFolder folder;
  ImageU8 mask(test::makeGeometry(12, 12, 12, {1.0, 2.0, 0.5}), 0);
  for (std::size_t k = 2; k < 6; ++k)
    for (std::size_t j = 3; j < 5; ++j)
      for (std::size_t i = 1; i < 7; ++i) mask.at(i, j, k) = 1;
  writeNifti(mask, folder / "box.nii.gz");
  const auto r = test::runCommand(kTumorvis + " ellipsoids " + folder / "box.nii.gz --tolerance 1e-9 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["components"].size(), 1u);
  const auto& c = j["components"][0];
  EXPECT_EQ(c["voxels"].get<int>(), 6 * 2 * 4);
  std::vector<double> radii = c["radii"].get<std::vector<double>>();
  std::sort(radii.begin(), radii.end());
  const double h = std::sqrt(3.0) / 2.0; // box of 6 x 1 mm, 2 x 2 mm, 4 x 0.5 mm
  EXPECT_NEAR(radii[0], h * 2.0, 1e-6);
  EXPECT_NEAR(radii[1], h * 4.0, 1e-6);
  EXPECT_NEAR(radii[2], h * 6.0, 1e-6);
}

TEST(CliErrors, Index_of_a_folder_without_a_study_manifest_exits_2_naming_it) {
  test::TempFolder folder;
  const auto r = test::runCommand(kTumorvis + " index --study " + folder.path() + " -o " + folder / "i.nii.gz");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(folder / "study.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "i.nii.gz"));
}

TEST(CliChange, Concentric_ball_masks_give_growth_only_and_a_vector_file) {
  test::TempFolder folder;
  auto ball = [](double r) {
    ImageU8 m(test::makeGeometry(36, 36, 36, {1.0, 1.0, 1.0}), 0);
    for (std::size_t k = 0; k < 36; ++k)
      for (std::size_t j = 0; j < 36; ++j)
        for (std::size_t i = 0; i < 36; ++i) m.at(i, j, k) = std::hypot(i - 18.0, j - 18.0, k - 18.0) <= r;
    return m;
  };
  writeNifti(ball(10), folder / "before.nii.gz");
  writeNifti(ball(14), folder / "after.nii.gz");
  const auto r = test::runCommand(kTumorvis + " change --before " + folder / "before.nii.gz --after " + folder / "after.nii.gz -o " +
                                  folder / "vectors.json --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shrink_voxels"].get<int>(), 0);
  EXPECT_NEAR(j["median_mm"].get<double>(), 4.0, 1.0);
  std::ifstream in(folder / "vectors.json");
  const auto vectors = nlohmann::json::parse(in)["vectors"];
  EXPECT_EQ(vectors.size(), j["vectors"].get<std::size_t>());
  EXPECT_EQ(vectors[0]["kind"], "growth");
  const auto s = test::runCommand(kTumorvis + " skeleton " + folder / "before.nii.gz -o " + folder / "skeleton.nii.gz --json");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out)["components"].get<int>(), 1);
  writeNifti(ImageU8(test::makeGeometry(20, 20, 20), 0), folder / "other-grid.nii.gz");
  const auto mismatch = test::runCommand(kTumorvis + " change --before " + folder / "before.nii.gz --after " + folder / "other-grid.nii.gz");
  EXPECT_EQ(mismatch.status, 2);
  EXPECT_NE(mismatch.err.find("other-grid.nii.gz"), std::string::npos) << mismatch.err;
}

TEST(CliRender, Auto_names_its_choice_and_reason_and_unknown_knobs_exit_2) {
  test::TempFolder folder;
  ImageU8 mask(test::makeGeometry(24, 24, 24, {1.0, 1.0, 1.0}), 0);
  for (std::size_t k = 6; k < 18; ++k)
    for (std::size_t j = 6; j < 18; ++j)
      for (std::size_t i = 6; i < 18; ++i) mask.at(i, j, k) = 200;
  writeNifti(mask, folder / "mask.nii.gz");
  // The mask as a binary volume through a TF that makes 200 opaque.
  std::ofstream(folder / "tf.json") << R"({"color": [[0, 1, 1, 1], [200, 1, 1, 1]], "opacity": [[0, 0], [100, 0], [200, 1]]})";
  const auto r = test::runCommand(kTumorvis + " render --volume " + folder / "mask.nii.gz --tf " + folder / "tf.json" +
                                  " --model auto --size 32x32 --json -o " + folder / "auto.png");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto frame = nlohmann::json::parse(r.out)["frames"][0];
  EXPECT_EQ(frame["model"], "phong");
  ASSERT_FALSE(frame["notes"].empty());
  EXPECT_NE(frame["notes"][0].get<std::string>().find("binary mask"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(folder / "auto.png"));
  const auto bad = test::runCommand(kTumorvis + " render --volume " + folder / "mask.nii.gz --model half-angle --set cone_samples=3 -o " +
                                    folder / "x.png");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("cone_samples"), std::string::npos);
  EXPECT_NE(bad.err.find("slices"), std::string::npos); // lists the knobs it has
  EXPECT_EQ(test::lineCount(bad.err), 1);
  EXPECT_FALSE(std::filesystem::exists(folder / "x.png"));
}
