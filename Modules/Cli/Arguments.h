#pragma once
/// The CLI's number parsers: every number taken from the command line goes through them
/// (the options declared in OptionDeclarations.h call them): finite and within the option's
/// range, or UsageError naming the option (exit 2) — a NaN camera angle or a negative thread
/// count never reaches the work. Written by hand because CLI11's own conversions accept
/// "nan", "inf" and "0x10" and its Range lets NaN through.
#include <string>
#include <utility>
#include <vector>

namespace tv::cli {

/// "lo..hi" as the messages and the help write a range (shortest decimals).
std::string rangeText(double lo, double hi);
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
