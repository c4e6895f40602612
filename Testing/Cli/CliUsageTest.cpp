// A bad command line through the real tumorvis command: every command refuses an unknown
// option, a missing value, a wrong enumeration value (naming the allowed ones) and NaN or
// infinity in every number with exit 2 and one line on stderr, before reading any file.
#include "Fixtures/TestFixtures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

/// The words of a message, split at spaces and the punctuation lists are written with.
std::set<std::string> words(const std::string& text) {
  std::set<std::string> out;
  std::string word;
  for (char c : text + " ") {
    if (std::string(" ,{}()'\n:").find(c) != std::string::npos) {
      if (!word.empty()) out.insert(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

/// Expects exit 2 with one line on stderr that contains `named`, nothing on stdout; returns stderr.
std::string expectUsageError(const std::string& arguments, const std::string& named) {
  SCOPED_TRACE(arguments);
  const test::CommandResult r = test::runCommand("timeout -s KILL 60 " + kTumorvis + " " + arguments);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << "stderr '" << r.err << "' does not name '" << named << "'";
  EXPECT_TRUE(r.out.empty()) << r.out;
  return r.err;
}

struct Command {
  std::string line;   ///< the command with its required options (files that need not exist)
  std::string valued; ///< one option of it that takes a value
};

/// Every command, with what it requires; the files do not exist (nothing is read before the
/// command line is checked) and `OUT` is the output.
std::vector<Command> everyCommand(const std::string& out) {
  const std::string pacs = " --host 127.0.0.1 --port 104 --called-aet PACS";
  return {
      {"info /nonexistent", ""},
      {"convert /nonexistent -o " + out + ".nii.gz", "--series"},
      {"sample-data " + out, "--seed"},
      {"register --fixed /nonexistent --moving /nonexistent -o " + out + ".tfm", "--samples"},
      {"index --study /nonexistent -o " + out + ".nii.gz", "--transforms"},
      {"stats /nonexistent", ""},
      {"ellipsoids /nonexistent", "--tolerance"},
      {"skeleton /nonexistent -o " + out + ".nii.gz", "-o"},
      {"change --before /nonexistent --after /nonexistent", "--region"},
      {"render --volume /nonexistent -o " + out + ".png", "--zoom"},
      {"compare --study /nonexistent -o " + out, "--lens"},
      {"slice --volume /nonexistent -o " + out + ".png", "--plane"},
      {"study import /nonexistent -o " + out, "--role"},
      {"seg import /nonexistent --reference /nonexistent -o " + out + ".nii.gz", "--segment"},
      {"seg export /nonexistent --reference /nonexistent -o " + out + ".dcm", "--timepoint"},
      {"pacs echo" + pacs, "--timeout"},
      {"pacs find" + pacs, "--modality"},
      {"pacs get" + pacs + " --study 1.2.3 -o " + out, "--listen"},
      {"pacs store" + pacs + " /nonexistent", "--calling-aet"},
      {"bench accuracy", "--models"},
      {"bench registration --study /nonexistent", "--bins"},
  };
}

} // namespace

TEST(CliUsage, Every_command_refuses_an_unknown_option_and_a_missing_value_in_one_line) {
  test::TempFolder folder;
  const std::string out = folder / "out";
  for (const Command& c : everyCommand(out)) {
    expectUsageError(c.line + " --no-such-option", "--no-such-option");
    if (!c.valued.empty()) expectUsageError(c.line + " " + c.valued, c.valued); // the value is missing
  }
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(CliUsage, Unknown_commands_and_subcommands_exit_2_in_one_line_listing_the_subcommands) {
  expectUsageError("frobnicate", "frobnicate");
  expectUsageError("--frobnicate", "--frobnicate");
  for (const auto& [group, subcommands] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"pacs", {"echo", "find", "get", "store"}}, {"study", {"import"}}, {"seg", {"import", "export"}},
           {"bench", {"accuracy", "registration"}}}) {
    for (const std::string& arguments : {group, group + " frobnicate"}) {
      SCOPED_TRACE(arguments);
      const test::CommandResult r = test::runCommand(kTumorvis + " " + arguments);
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
      for (const std::string& s : subcommands) EXPECT_TRUE(words(r.err).count(s)) << s << " not in: " << r.err;
    }
  }
}

TEST(CliUsage, A_wrong_enumeration_value_exits_2_naming_the_option_and_every_allowed_value) {
  test::TempFolder folder;
  const std::string render = "render --volume /nonexistent -o " + (folder / "out.png");
  const std::string slice = "slice --volume /nonexistent -o " + (folder / "out.png");
  const std::string pacs = "pacs find --host 127.0.0.1 --port 104 --called-aet PACS";
  // The allowed values as the README lists them (for pacs --modality the two it names).
  const std::vector<std::string> models = {"none", "phong", "half-angle", "directional-occlusion", "multidirectional-occlusion",
                                           "shadow-volume", "spherical-harmonics", "ambient-occlusion"};
  std::vector<std::string> modelsAndAuto = models;
  modelsAndAuto.push_back("auto");
  const std::vector<std::string> masks = {"T1", "T2", "PET"};
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {render + " --model phongg", "--model", modelsAndAuto},
      {render + " --task depth", "--task", {"relative-depth", "absolute-depth", "relative-size"}},
      {slice + " --plane transverse", "--plane", {"axial", "coronal", "sagittal"}},
      {slice + " --preset lung", "--preset", {"brain", "t2", "pet-suv"}},
      {slice + " --overlay /nonexistent --change-mask T3", "--change-mask", masks},
      {"compare --study /nonexistent -o " + (folder / "c-") + " --change-region t1", "--change-region", masks},
      {"change --study /nonexistent --region FLAIR", "--region", masks},
      {"ellipsoids /nonexistent --region T1+T2+T3", "--region",
       {"T1", "T2", "PET", "T1-2", "T2-2", "PET-2", "T1+T2", "T1+PET", "T2+PET", "T1+T2+PET"}},
      {pacs + " --modality XA", "--modality", {"MR", "PT"}},
      {"bench accuracy --models phong,gouraud", "--models", models},
  };
  for (const auto& [arguments, option, allowed] : cases) {
    const std::string err = expectUsageError(arguments, option);
    const std::set<std::string> said = words(err);
    for (const std::string& value : allowed) EXPECT_TRUE(said.count(value)) << value << " not listed in: " << err;
  }
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(CliNumbers, Every_number_option_refuses_NaN_and_infinity_naming_the_option) {
  test::TempFolder folder;
  const std::string out = folder / "out";
  const std::string pacs = " --host 127.0.0.1 --port 104 --called-aet PACS";
  // {command, option, value with X where the bad number goes}
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"render --volume /nonexistent -o " + out + ".png", "--step", "X"},
      {"render --volume /nonexistent -o " + out + ".png", "--zoom", "X"},
      {"render --volume /nonexistent -o " + out + ".png", "--early-termination", "X"},
      {"render --volume /nonexistent -o " + out + ".png", "--threads", "X"},
      {"render --volume /nonexistent -o " + out + ".png", "--orbit", "X"},
      {"render --volume /nonexistent -o " + out + ".png", "--size", "64xX"},
      {"render --volume /nonexistent -o " + out + ".png", "--view", "0,X"},
      {"render --volume /nonexistent -o " + out + ".png", "--light", "X,0"},
      {"compare --study /nonexistent -o " + out, "--size", "X"},
      {"compare --study /nonexistent -o " + out, "--timepoint", "X"},
      {"compare --study /nonexistent -o " + out, "--lens", "0,0,0,X"},
      {"compare --study /nonexistent -o " + out, "--change-height-map", "X"},
      {"compare --study /nonexistent -o " + out, "--repeat", "X"},
      {"slice --volume /nonexistent -o " + out + ".png", "--position", "0,X,0"},
      {"slice --volume /nonexistent -o " + out + ".png", "--window", "X,100"},
      {"slice --volume /nonexistent -o " + out + ".png", "--size", "X"},
      {"slice --volume /nonexistent -o " + out + ".png", "--timepoint", "X"},
      {"slice --volume /nonexistent --fuse /nonexistent -o " + out + ".png", "--fuse-window", "100,X"},
      {"slice --volume /nonexistent --fuse /nonexistent -o " + out + ".png", "--fuse-opacity", "X"},
      {"slice --volume /nonexistent --overlay /nonexistent -o " + out + ".png", "--opacity", "X"},
      {"register --fixed /nonexistent --moving /nonexistent -o " + out + ".tfm", "--samples", "X"},
      {"ellipsoids /nonexistent", "--tolerance", "X"},
      {"sample-data " + out, "--seed", "X"},
      {"study import /nonexistent -o " + out, "--visit-days", "X"},
      {"seg export /nonexistent --reference /nonexistent -o " + out + ".dcm", "--timepoint", "X"},
      {"pacs echo --host 127.0.0.1 --called-aet PACS", "--port", "X"},
      {"pacs echo" + pacs, "--timeout", "X"},
      {"pacs get" + pacs + " --study 1.2.3 -o " + out + " --move-to ME", "--listen", "X"},
      {"bench accuracy", "--size", "X"},
      {"bench registration --study /nonexistent", "--samples", "X"},
      {"bench registration --study /nonexistent", "--bins", "X"},
      {"bench registration --study /nonexistent", "--sigmas", "2,X"},
      {"bench registration --study /nonexistent", "--shrink", "X,1"},
      {"bench registration --study /nonexistent", "--match", "X"},
  };
  auto withValue = [](std::string form, const std::string& bad) { return form.replace(form.find('X'), 1, bad); };
  for (const auto& [command, option, form] : cases) expectUsageError(command + " " + option + " " + withValue(form, "nan"), option);
  // Infinities and overflow through one option of each kind: a number, a pair, a size, a list.
  for (const auto& [command, option, form] : cases)
    if ((command.rfind("render", 0) == 0 && (option == "--zoom" || option == "--view" || option == "--size")) || option == "--sigmas")
      for (const std::string bad : {"inf", "-inf", "1e999"}) expectUsageError(command + " " + option + " " + withValue(form, bad), option);
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(CliNumbers, Whole_number_options_take_digits_only) {
  // CLI11's own conversion reads "0x10" as 16 and "010" as 8; the options take decimal digits.
  for (const std::string bad : {"0x10", "1e2", "2.0", " 5", ""})
    expectUsageError("render --volume /nonexistent -o /nonexistent/out.png --threads '" + bad + "'", "--threads");
}
