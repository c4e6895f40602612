#pragma once
/// A small parser for "subcommand POSITIONAL... --option VALUE --flag" command lines.
/// Written by hand: Qt's QCommandLineParser would pull Qt into the CLI, and the options
/// here are few and simple.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tv::cli {

class Arguments {
public:
  /// `valued` lists options that take a value (e.g. "-o", "--series"); every other
  /// "-x"/"--x" is a flag. Unknown options are errors (UsageError).
  Arguments(int argc, char** argv, int first, const std::set<std::string>& valued, const std::set<std::string>& flags);
  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  /// The last value given for `name` (an option given twice keeps the second).
  std::optional<std::string> value(const std::string& name) const;
  /// Every value given for a repeatable option, in command-line order.
  std::vector<std::string> values(const std::string& name) const;

private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> repeated_;
};

/// A number option's value, or UsageError naming the option.
double parseNumber(const std::string& text, const std::string& option);
/// "A,B,..." with exactly `count` numbers, or UsageError naming the option.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& option);
inline std::pair<double, double> parsePair(const std::string& text, const std::string& option) {
  const std::vector<double> v = parseNumbers(text, 2, option);
  return {v[0], v[1]};
}

/// Bad command line: printed as one line with a hint to --help, exit 2.
struct UsageError {
  std::string message;
};

} // namespace tv::cli
