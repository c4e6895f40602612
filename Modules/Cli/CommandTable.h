#pragma once
/// The `tumorvis` command line, declared with CLI11: one subcommand per Command*.cpp, each
/// with its own options struct (plain data, defaults as member initialisers), a `declare`
/// that binds the struct's fields to options (OptionDeclarations.h) and a `run` that reads only
/// the struct. `tumorvis CMD --help` is generated from those declarations; there is no usage
/// text written by hand. A bad command line (unknown option or command, missing or bad value)
/// is a UsageError: one line, exit 2.
#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tv::cli {

class CommandTable {
public:
  CommandTable();
  CLI::App& top() { return app_; }

  /// A command that only groups subcommands (`pacs`, `study`, `seg`, `bench`).
  CLI::App& group(CLI::App& parent, const std::string& name, const std::string& description);
  /// A command: `declare` binds its options to a fresh Options, `run` gets them once parsed.
  template <class Options>
  void add(CLI::App& parent, const std::string& name, const std::string& description, void (*declare)(CLI::App&, Options&),
           int (*run)(const Options&)) {
    auto options = std::make_shared<Options>();
    CLI::App& command = leaf(parent, name, description);
    declare(command, *options);
    runs_[&command] = [options, run] { return run(*options); };
  }

  /// Parses the command line (argv[0] is the program) and runs the command it names. Prints
  /// the generated help for --help (exit 0) and the version for --version; throws UsageError
  /// for a bad command line, and whatever the command throws.
  int run(int argc, char** argv);
  /// "render", "pacs get": the command the command line named, as far as it was parsed.
  std::string chosenPath() const;
  /// The help of the whole program or of the command at `path` ("pacs get").
  std::string help(const std::vector<std::string>& path = {}) const;

private:
  CLI::App& leaf(CLI::App& parent, const std::string& name, const std::string& description);
  std::vector<CLI::App*> chosenChain() const;

  CLI::App app_;
  bool version_ = false;
  std::map<const CLI::App*, std::function<int()>> runs_;
};

} // namespace tv::cli
