// No command ever removes a user's file or folder: an output path that is a folder is refused
// before any work, a regular file is replaced only at the end, and `sample-data` regenerates
// only a folder holding nothing but its own files.
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

void writeText(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A 16^3 ball, enough for render and convert.
std::string writeSmallVolume(const test::TempFolder& folder) {
  const std::string path = folder / "ball.nii.gz";
  writeNifti(test::makeVolume(test::makeGeometry(16, 16, 16),
                              [](std::size_t i, std::size_t j, std::size_t k) {
                                const double x = double(i) - 7.5, y = double(j) - 7.5, z = double(k) - 7.5;
                                return x * x + y * y + z * z < 36.0 ? 1000.0f : 0.0f;
                              }),
             path);
  return path;
}

void expectRefusedNamingIt(const test::CommandResult& r, const std::string& path) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
}

} // namespace

TEST(CliOutputs, Render_into_an_existing_folder_exits_2_and_leaves_the_folder_untouched) {
  test::TempFolder folder;
  const std::string volume = writeSmallVolume(folder);
  writeText(folder / "results/report.txt", "mine");
  const std::string render = kTumorvis + " render --volume " + volume + " --size 32x32 -o ";
  expectRefusedNamingIt(test::runCommand(render + folder / "results"), folder / "results");
  expectRefusedNamingIt(test::runCommand(render + folder / "results/"), folder / "results/");
  expectRefusedNamingIt(test::runCommand(render + folder / "new/"), folder / "new/");
  EXPECT_EQ(readText(folder / "results/report.txt"), "mine");
  EXPECT_FALSE(fs::exists(folder / "new"));
}

TEST(CliOutputs, Output_dot_is_refused_and_the_current_folder_keeps_its_files) {
  test::TempFolder folder;
  const std::string volume = writeSmallVolume(folder);
  writeText(folder / "work/a.txt", "a");
  const auto r = test::runCommand("cd " + folder / "work" + " && " + kTumorvis + " render --volume " + volume +
                                  " --size 32x32 -o .");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_EQ(readText(folder / "work/a.txt"), "a");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder / "work"), fs::directory_iterator()), 1);
}

TEST(CliOutputs, Convert_onto_a_folder_named_like_a_NIfTI_file_keeps_the_folder) {
  test::TempFolder folder;
  const std::string volume = writeSmallVolume(folder);
  writeText(folder / "victim.nii.gz/inside.txt", "mine");
  expectRefusedNamingIt(test::runCommand(kTumorvis + " convert " + volume + " -o " + folder / "victim.nii.gz"),
                        folder / "victim.nii.gz");
  EXPECT_EQ(readText(folder / "victim.nii.gz/inside.txt"), "mine");
}

TEST(CliOutputs, An_existing_output_file_is_replaced_on_success_and_kept_on_failure) {
  test::TempFolder folder;
  const std::string volume = writeSmallVolume(folder);
  writeText(folder / "out.png", "old picture");
  // A bad transfer function fails after the output path was accepted: the old file stays.
  const auto failed = test::runCommand(kTumorvis + " render --volume " + volume + " --tf " + folder / "missing.json" +
                                       " --size 32x32 -o " + folder / "out.png");
  EXPECT_EQ(failed.status, 2) << failed.err;
  EXPECT_EQ(readText(folder / "out.png"), "old picture");
  const auto ok = test::runCommand(kTumorvis + " render --volume " + volume + " --size 32x32 -o " + folder / "out.png");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(readText(folder / "out.png").substr(1, 3), "PNG");
  for (const auto& entry : fs::directory_iterator(folder.path()))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST(CliOutputs, Sample_data_refuses_a_folder_that_only_claims_to_be_a_sample_study) {
  test::TempFolder folder;
  writeText(folder / "study/study.json", R"({"format": "tumorvis-sample-study"})");
  writeText(folder / "study/thesis.tex", "mine");
  expectRefusedNamingIt(test::runCommand(kTumorvis + " sample-data " + folder / "study"), folder / "study");
  EXPECT_EQ(readText(folder / "study/thesis.tex"), "mine");
  // A manifest cannot make the generator delete files outside its folder.
  writeText(folder / "outside.txt", "mine");
  writeText(folder / "evil/study.json", R"({"format": "tumorvis-sample-study", "files": ["study.json", "../outside.txt"]})");
  EXPECT_EQ(test::runCommand(kTumorvis + " sample-data " + folder / "evil").status, 2);
  EXPECT_EQ(readText(folder / "outside.txt"), "mine");
}

TEST(CliOutputs, Sample_data_regenerates_its_own_files_only_when_nothing_else_is_there) {
  test::TempFolder folder;
  const std::string study = folder / "study";
  ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + study).status, 0);
  const auto manifest = nlohmann::json::parse(readText(study + "/study.json"));
  // The manifest lists exactly the files that are there (study.json included).
  std::set<std::string> listed, present;
  for (const auto& f : manifest.at("files")) listed.insert(f.get<std::string>());
  for (const auto& entry : fs::recursive_directory_iterator(study))
    if (!entry.is_directory()) present.insert(entry.path().lexically_relative(study).generic_string());
  EXPECT_EQ(listed, present);
  EXPECT_TRUE(listed.count("study.json") && listed.count("truth.json"));

  writeText(study + "/tp1/notes.txt", "mine");
  const auto refused = test::runCommand(kTumorvis + " sample-data " + study);
  expectRefusedNamingIt(refused, study);
  EXPECT_NE(refused.err.find("tp1/notes.txt"), std::string::npos) << refused.err;
  EXPECT_EQ(readText(study + "/tp1/notes.txt"), "mine");
  for (const std::string& f : listed) EXPECT_TRUE(fs::exists(study + "/" + f)) << f;

  fs::remove(study + "/tp1/notes.txt");
  ASSERT_EQ(test::runCommand(kTumorvis + " sample-data " + study).status, 0);
  std::set<std::string> again;
  for (const auto& entry : fs::recursive_directory_iterator(study))
    if (!entry.is_directory()) again.insert(entry.path().lexically_relative(study).generic_string());
  EXPECT_EQ(again, listed);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.path()), fs::directory_iterator()), 1); // no temporaries left
}
