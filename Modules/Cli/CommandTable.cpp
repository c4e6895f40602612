#include "CommandTable.h"

#include "Arguments.h"

#include "Core/Resources.h"

#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

const char* kExitStatus = "exit status: 0 success, 2 bad input or usage, 1 internal error, 130 cancelled";

std::string subcommandNames(const CLI::App& group) {
  std::string names;
  for (const CLI::App* c : group.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + c->get_name();
  return names;
}

} // namespace

CommandTable::CommandTable() : app_("Compare brain-tumor segmentations of T1, T2 and PET at two time points.", "tumorvis") {
  // An option given twice keeps its last value (repeatable options say otherwise).
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app_.get_formatter()->column_width(34);
  app_.add_flag("--version", version_, "the version and the presets folder in use");
  app_.footer(std::string("`tumorvis COMMAND --help` shows a command's options.\n") + kExitStatus);
  app_.require_subcommand(0, 1);
  app_.allow_extras(); // an unknown command is reported below, in one line
}

CLI::App& CommandTable::group(CLI::App& parent, const std::string& name, const std::string& description) {
  CLI::App* g = parent.add_subcommand(name, description);
  g->require_subcommand(0, 1);
  g->allow_extras();
  g->footer(kExitStatus);
  return *g;
}

CLI::App& CommandTable::leaf(CLI::App& parent, const std::string& name, const std::string& description) {
  CLI::App* command = parent.add_subcommand(name, description);
  command->allow_extras(false);
  command->require_subcommand(0, 0);
  command->footer(kExitStatus);
  return *command;
}

std::vector<CLI::App*> CommandTable::chosenChain() const {
  std::vector<CLI::App*> chain;
  for (const CLI::App* app = &app_;;) {
    const auto chosen = app->get_subcommands();
    if (chosen.empty()) return chain;
    chain.push_back(chosen.front());
    app = chosen.front();
  }
}

std::string CommandTable::chosenPath() const {
  std::string path;
  for (const CLI::App* app : chosenChain()) path += (path.empty() ? "" : " ") + app->get_name();
  return path;
}

std::string CommandTable::help(const std::vector<std::string>& path) const {
  const CLI::App* app = &app_;
  std::string above; // the usage line's words before the command's name
  for (const std::string& name : path) {
    const CLI::App* next = nullptr;
    for (const CLI::App* c : app->get_subcommands([](const CLI::App*) { return true; }))
      if (c->get_name() == name) next = c;
    if (!next) throw UsageError{"unknown command '" + name + "'"};
    above = app == &app_ ? "tumorvis" : above + " " + app->get_name();
    app = next;
  }
  return app == &app_ ? app_.help() : app->help(above);
}

int CommandTable::run(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(help().c_str(), stderr);
    return 2;
  }
  if (std::string(argv[1]) == "help") { // `tumorvis help [COMMAND...]` is `tumorvis [COMMAND...] --help`
    std::cout << help(std::vector<std::string>(argv + 2, argv + argc));
    return 0;
  }
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help(); // CLI11 hands this to the command that --help followed
    return 0;
  } catch (const CLI::ExtrasError&) {
    const std::vector<CLI::App*> chain = chosenChain();
    const std::string word = chain.empty() || chain.back()->remaining().empty() ? "" : chain.back()->remaining().front();
    if (word.size() > 1 && word[0] == '-') throw UsageError{"unknown option " + word};
    throw UsageError{"unexpected argument '" + word + "'"};
  } catch (const CLI::ParseError& e) {
    throw UsageError{e.what()};
  }
  const std::vector<CLI::App*> chain = chosenChain();
  // Words no command took: an unknown command or subcommand, an option before the command.
  const CLI::App* parent = &app_;
  for (std::size_t level = 0; level <= chain.size(); ++level) {
    const auto extra = parent->remaining();
    if (!extra.empty()) {
      const std::string& word = extra.front();
      if (word.size() > 1 && word[0] == '-') throw UsageError{"unknown option " + word};
      if (level < chain.size() && runs_.count(chain.back())) throw UsageError{"unexpected argument '" + word + "'"};
      if (parent == &app_) throw UsageError{"unknown command '" + word + "'"};
      throw UsageError{"unknown " + parent->get_name() + " subcommand '" + word + "' (" + subcommandNames(*parent) + ")"};
    }
    if (level < chain.size()) parent = chain[level];
  }
  if (version_ && chain.empty()) {
    std::printf("tumorvis %s\nresources: %s\n", TUMORVIS_VERSION, resourcesFolder().c_str());
    return 0;
  }
  if (chain.empty()) throw UsageError{"no command given"};
  const auto run = runs_.find(chain.back());
  if (run == runs_.end())
    throw UsageError{chain.back()->get_name() + " needs a subcommand: " + subcommandNames(*chain.back())};
  return run->second();
}

} // namespace tv::cli
