#pragma once
/// A small parser for "subcommand POSITIONAL... --option VALUE --flag" command lines.
/// Written by hand: Qt's QCommandLineParser would pull Qt into the CLI, and the options
/// here are few and simple. Every number taken from the command line goes through the
/// parsers below: finite and within the option's range, or UsageError naming the option
/// (exit 2) — a NaN camera angle or a negative thread count never reaches the work.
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

  /// The option's number within [lo, hi], or `fallback` when the option is absent.
  double number(const std::string& name, double fallback, double lo, double hi) const;
  /// The option's whole number within [lo, hi], or `fallback` when the option is absent.
  long integer(const std::string& name, long fallback, long lo, long hi) const;

private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> repeated_;
};

/// A finite number within [lo, hi], or UsageError naming the option and the range.
double parseNumber(const std::string& text, const std::string& option, double lo, double hi);
/// A whole number (decimal digits, optional sign) within [lo, hi], or UsageError.
long parseInteger(const std::string& text, const std::string& option, long lo, long hi);
/// "A,B,..." with exactly `count` finite numbers, each within [lo, hi], or UsageError.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& option, double lo, double hi);
/// "A,B,..." with one or more finite numbers, each within [lo, hi], or UsageError.
std::vector<double> parseNumberList(const std::string& text, const std::string& option, double lo, double hi);
inline std::pair<double, double> parsePair(const std::string& text, const std::string& option, double lo, double hi) {
  const std::vector<double> v = parseNumbers(text, 2, option, lo, hi);
  return {v[0], v[1]};
}

struct ImageSize {
  int width = 0, height = 0;
};
/// "WxH" (or "N" for N x N when `squareAllowed`), whole numbers within [lo, hi], or UsageError.
ImageSize parseSize(const std::string& text, const std::string& option, int lo, int hi, bool squareAllowed);

/// Bad command line: printed as one line with a hint to --help, exit 2.
struct UsageError {
  std::string message;
};

/// Cancelled after some outputs were complete and kept: `kept` says which (exit 130).
struct CancelledKeeping {
  std::string kept;
};

} // namespace tv::cli
