// Outputs are committed atomically and never replace anything but what they own.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "Core/PendingFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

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

} // namespace

TEST(OutputFiles, An_existing_folder_or_a_trailing_slash_is_refused_as_an_output_file) {
  test::TempFolder folder;
  writeText(folder / "results/keep.txt", "mine");
  EXPECT_THROW(checkOutputFile(folder / "results"), InputError);
  EXPECT_THROW(checkOutputFile(folder / "results/"), InputError);
  EXPECT_THROW(checkOutputFile(folder / "new/"), InputError);
  EXPECT_THROW(checkOutputFile("."), InputError);
  EXPECT_THROW(checkOutputFile(folder / "missing/out.png"), InputError);
  EXPECT_THROW(PendingFile(folder / "results"), InputError);
  EXPECT_NO_THROW(checkOutputFile(folder / "out.png"));
  EXPECT_EQ(readText(folder / "results/keep.txt"), "mine");
}

TEST(OutputFiles, A_pending_file_replaces_an_existing_file_only_at_commit) {
  test::TempFolder folder;
  writeText(folder / "out.txt", "old");
  {
    PendingFile pending(folder / "out.txt");
    writeText(pending.temporaryPath(), "new");
    EXPECT_EQ(readText(folder / "out.txt"), "old");
    pending.commit();
  }
  EXPECT_EQ(readText(folder / "out.txt"), "new");
  {
    PendingFile abandoned(folder / "out.txt");
    writeText(abandoned.temporaryPath(), "half");
  }
  EXPECT_EQ(readText(folder / "out.txt"), "new");
  EXPECT_EQ(listFolderEntries(folder.path()), std::vector<std::string>{"out.txt"});
}

TEST(OutputFiles, A_folder_appearing_at_the_target_before_commit_is_kept_and_the_commit_refused) {
  test::TempFolder folder;
  PendingFile pending(folder / "out.txt");
  writeText(pending.temporaryPath(), "new");
  writeText(folder / "out.txt/user.txt", "mine");
  EXPECT_THROW(pending.commit(), InputError);
  EXPECT_EQ(readText(folder / "out.txt/user.txt"), "mine");
}

TEST(OutputFolders, A_new_folder_appears_whole_at_commit_and_not_at_all_without_it) {
  test::TempFolder folder;
  {
    PendingFolder abandoned(folder / "study");
    writeText(abandoned.temporaryPath() + "/a.txt", "a");
  }
  EXPECT_TRUE(listFolderEntries(folder.path()).empty());
  PendingFolder pending(folder / "study");
  writeText(pending.temporaryPath() + "/sub/a.txt", "a");
  EXPECT_FALSE(pending.commit().has_value());
  EXPECT_EQ(readText(folder / "study/sub/a.txt"), "a");
  EXPECT_EQ(listFolderEntries(folder.path()), (std::vector<std::string>{"study", "study/sub", "study/sub/a.txt"}));
}

TEST(OutputFolders, Replacing_a_folder_removes_exactly_its_owned_files) {
  test::TempFolder folder;
  writeText(folder / "study/tp1/x.dcm", "old");
  writeText(folder / "study/study.json", "{}");
  PendingFolder pending(folder / "study");
  writeText(pending.temporaryPath() + "/tp1/y.dcm", "new");
  EXPECT_FALSE(pending.commit({"study.json", "tp1/x.dcm"}).has_value());
  EXPECT_EQ(listFolderEntries(folder / "study"), (std::vector<std::string>{"tp1", "tp1/y.dcm"}));
  EXPECT_EQ(listFolderEntries(folder.path()), (std::vector<std::string>{"study", "study/tp1", "study/tp1/y.dcm"}));
}

TEST(OutputFolders, A_folder_holding_a_file_it_does_not_own_is_refused_and_left_untouched) {
  test::TempFolder folder;
  writeText(folder / "study/tp1/x.dcm", "old");
  writeText(folder / "study/tp1/notes.txt", "mine");
  EXPECT_THROW(checkFolderHoldsOnly(folder / "study", {"tp1/x.dcm"}), InputError);
  {
    PendingFolder pending(folder / "study");
    writeText(pending.temporaryPath() + "/tp1/x.dcm", "new");
    try {
      pending.commit({"tp1/x.dcm"});
      FAIL() << "commit replaced a folder holding a user's file";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("tp1/notes.txt"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(readText(folder / "study/tp1/notes.txt"), "mine");
  EXPECT_EQ(readText(folder / "study/tp1/x.dcm"), "old");
  EXPECT_EQ(listFolderEntries(folder.path()),
            (std::vector<std::string>{"study", "study/tp1", "study/tp1/notes.txt", "study/tp1/x.dcm"}));
}

TEST(OutputFolders, A_file_at_the_target_is_refused) {
  test::TempFolder folder;
  writeText(folder / "study", "a file");
  EXPECT_THROW(PendingFolder(folder / "study"), InputError);
  EXPECT_EQ(readText(folder / "study"), "a file");
}
