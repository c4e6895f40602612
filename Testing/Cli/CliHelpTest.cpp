// `tumorvis COMMAND --help` is generated from the commands' CLI11 declarations. These tests
// compare it with two lists kept independently of those declarations: the options main's
// hand-written parser accepted (its `valued` and `flags` sets per command, commit 58ba741,
// written out below) and the options the README's command table documents (parsed from
// README.md). Every command and subcommand is covered.
#include "Fixtures/TestFixtures.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

using Options = std::set<std::string>;

const Options kPacsConnection = {"--host", "--port", "--called-aet", "--calling-aet", "--timeout"};

Options with(Options options, const Options& more) {
  options.insert(more.begin(), more.end());
  return options;
}

/// What the hand-written parser accepted, per command (Arguments' `valued` and `flags`; `seg`
/// shared one set and refused --regions/--timepoint on import and --segment on export).
const std::map<std::string, Options>& handWrittenOptions() {
  static const std::map<std::string, Options> options = {
      {"info", {"--json"}},
      {"convert", {"-o", "--series", "--suv"}},
      {"sample-data", {"--t1", "--brain", "--seed"}},
      {"register", {"--fixed", "--moving", "-o", "--resampled", "--samples", "--json"}},
      {"index",
       {"-o", "--reference", "--study", "--transforms", "--transforms-out", "--t1", "--t2", "--pet", "--t1-2", "--t2-2", "--pet-2",
        "--transform-t1", "--transform-t2", "--transform-pet", "--transform-t1-2", "--transform-t2-2", "--transform-pet-2"}},
      {"stats", {"--json"}},
      {"ellipsoids", {"--region", "--tolerance", "--json", "--no-away-steps"}},
      {"skeleton", {"-o", "--json"}},
      {"change", {"--before", "--after", "--study", "--region", "--transforms", "-o", "--json"}},
      {"render",
       {"--volume", "--tf", "--model", "--step", "--size", "--view", "--zoom", "--light", "--orbit", "--threads",
        "--early-termination", "--set", "--task", "--brain-mask", "-o", "--ssao", "--depth-darkening", "--contours", "--json",
        "--last", "--no-skipping", "--probe"}},
      {"compare",
       {"--study", "--transforms", "--size", "--timepoint", "--lens", "--repeat", "--change-region", "--change-height-map", "-o",
        "--json", "--change-arrows", "--change-skeleton"}},
      {"slice",
       {"--volume", "--overlay", "--timepoint", "--plane", "--position", "--window", "--preset", "--size", "--fuse", "--fuse-window",
        "--fuse-opacity", "--fuse-transform", "--opacity", "--change-mask", "-o", "--json", "--nearest", "--no-annotations",
        "--contours"}},
      {"study import",
       with(kPacsConnection, {"-o", "--role", "--mask", "--segment", "--patient", "--reference-date", "--followup-date", "--from-pacs",
                              "--cache", "--visit-days", "--brain-mask", "--json"})},
      {"seg import", {"-o", "--reference", "--segment"}},
      {"seg export", {"-o", "--reference", "--timepoint", "--regions"}},
      {"pacs echo", kPacsConnection},
      {"pacs find", with(kPacsConnection, {"--patient", "--name", "--date", "--modality", "--study", "--json"})},
      {"pacs get", with(kPacsConnection, {"--study", "--series", "-o", "--move-to", "--listen", "--json"})},
      {"pacs store", with(kPacsConnection, {"--json"})},
      {"bench accuracy", {"--csv", "--plot", "--volume", "--size", "--models", "--json", "--truth"}},
      {"bench registration",
       {"--study", "--brain", "--samples", "--bins", "--sigmas", "--shrink", "--only", "--match", "--json", "--elastix", "--bspline",
        "--via-own-t1"}},
  };
  return options;
}

bool isNameCharacter(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; }

/// The option names a help text lists: the first column of its option lines ("  -h,--help ...",
/// "  --zoom Z=1 ..."), split at commas.
Options helpOptions(const std::string& help) {
  Options names;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  -", 0) != 0) continue;
    std::size_t i = 2;
    while (i < line.size() && line[i] == '-') {
      std::size_t end = i;
      while (end < line.size() && (line[end] == '-' || isNameCharacter(line[end]))) ++end;
      names.insert(line.substr(i, end - i));
      if (end >= line.size() || line[end] != ',') break;
      i = end + 1;
    }
  }
  return names;
}

/// The options a README table cell names: "-o" and every "--name" that starts a word.
Options cellOptions(const std::string& cell) {
  Options names;
  for (std::size_t i = 0; i + 1 < cell.size(); ++i) {
    if (cell[i] != '-' || (i > 0 && isNameCharacter(cell[i - 1]))) continue;
    std::size_t end = i + 1;
    while (end < cell.size() && isNameCharacter(cell[end])) ++end;
    const std::string name = cell.substr(i, end - i);
    if (name == "-o" || (name.size() > 2 && name[1] == '-')) names.insert(name);
    i = end;
  }
  return names;
}

/// README.md's command table: for each row's first cell, the command ("render", "pacs get",
/// "" for `tumorvis --help`) and the options the cell names.
std::vector<std::pair<std::string, Options>> readmeCommands() {
  std::vector<std::pair<std::string, Options>> rows;
  std::istringstream lines(test::readText(TUMORVIS_README));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `tumorvis ", 0) != 0) continue;
    std::size_t end = 1; // the first cell ends at the first "|" that is not "\|"
    while (end < line.size() && !(line[end] == '|' && line[end - 1] != '\\')) ++end;
    const std::string cell = line.substr(1, end - 1);
    std::istringstream words(cell.substr(cell.find("tumorvis ") + 9));
    std::string command;
    for (std::string word; words >> word;) {
      if (word.empty() || !std::islower(static_cast<unsigned char>(word[0]))) break;
      command += (command.empty() ? "" : " ") + (word.back() == '`' ? word.substr(0, word.size() - 1) : word);
      if (word.back() == '`') break;
    }
    rows.emplace_back(command, cellOptions(cell));
  }
  return rows;
}

std::string joined(const Options& options) {
  std::string text;
  for (const auto& o : options) text += (text.empty() ? "" : " ") + o;
  return text;
}

} // namespace

TEST(CliHelp, Every_command_s_help_lists_exactly_the_options_the_hand_written_parser_accepted) {
  for (const auto& [command, accepted] : handWrittenOptions()) {
    SCOPED_TRACE(command);
    const test::CommandResult r = test::runCommand(kTumorvis + " " + command + " --help");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("Usage: tumorvis " + command), std::string::npos) << r.out;
    const Options listed = helpOptions(r.out);
    const Options expected = with(accepted, {"-h", "--help"});
    Options missing, extra;
    for (const auto& o : expected)
      if (!listed.count(o)) missing.insert(o);
    for (const auto& o : listed)
      if (!expected.count(o)) extra.insert(o);
    EXPECT_TRUE(missing.empty()) << "not in the help: " << joined(missing) << "\n" << r.out;
    EXPECT_TRUE(extra.empty()) << "not accepted before: " << joined(extra) << "\n" << r.out;
  }
}

TEST(CliHelp, Every_option_the_README_table_documents_is_in_its_command_s_help) {
  const auto rows = readmeCommands();
  ASSERT_GE(rows.size(), 24u); // one row per command form, as README.md has them
  std::set<std::string> commands;
  for (const auto& [command, documented] : rows) {
    SCOPED_TRACE("README row of `tumorvis " + command + "`");
    commands.insert(command);
    const test::CommandResult r = test::runCommand(kTumorvis + " " + command + " --help");
    ASSERT_EQ(r.status, 0) << r.err;
    const Options listed = helpOptions(r.out);
    for (const auto& o : documented) EXPECT_TRUE(listed.count(o)) << o << " is not in the help:\n" << r.out;
  }
  // The README documents every command the hand-written parser knew.
  for (const auto& entry : handWrittenOptions()) EXPECT_TRUE(commands.count(entry.first)) << entry.first;
}

TEST(CliHelp, The_program_s_help_lists_every_command_and_help_COMMAND_equals_COMMAND_help) {
  const test::CommandResult top = test::runCommand(kTumorvis + " --help");
  ASSERT_EQ(top.status, 0) << top.err;
  for (const char* command : {"info", "convert", "sample-data", "register", "index", "stats", "ellipsoids", "skeleton", "change",
                              "render", "compare", "slice", "study", "seg", "pacs", "bench"})
    EXPECT_NE(top.out.find("\n  " + std::string(command) + " "), std::string::npos) << command << "\n" << top.out;
  EXPECT_TRUE(helpOptions(top.out).count("--version")) << top.out;
  for (const char* group : {"pacs", "study", "seg", "bench"}) {
    const test::CommandResult r = test::runCommand(kTumorvis + " " + group + " --help");
    EXPECT_EQ(r.status, 0) << group;
    EXPECT_NE(r.out.find("Usage: tumorvis " + std::string(group)), std::string::npos) << r.out;
  }
  EXPECT_NE(test::runCommand(kTumorvis + " pacs --help").out.find("store"), std::string::npos);
  for (const char* command : {"render", "pacs get", "study import"}) {
    const test::CommandResult help = test::runCommand(kTumorvis + " help " + command);
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_EQ(help.out, test::runCommand(kTumorvis + " " + command + " --help").out) << command;
  }
  // No command at all: the program's help on stderr, exit 2, as before.
  const test::CommandResult none = test::runCommand(kTumorvis);
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(none.out.empty());
  EXPECT_NE(none.err.find("render"), std::string::npos);
}

TEST(CliHelp, Render_s_help_names_the_README_s_models_and_presets) {
  // The README's list of MODEL values and the presets it names in Resources/TransferFunctions.
  const test::CommandResult r = test::runCommand(kTumorvis + " render --help");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"none", "phong", "half-angle", "directional-occlusion", "multidirectional-occlusion", "shadow-volume",
                           "spherical-harmonics", "ambient-occlusion", "auto", "t1-brain", "t1-skin", "relative-depth",
                           "absolute-depth", "relative-size"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << "\n" << r.out;
}
