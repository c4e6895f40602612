#include "Arguments.h"

#include "Core/NumberText.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cstdlib>
#include <optional>

namespace tv::cli {

namespace {

/// The whole text as one finite number, or nothing ("nan", "inf", "1e999", "3x", "" fail).
std::optional<double> finiteNumber(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

} // namespace

std::string rangeText(double lo, double hi) { return shortNumber(lo) + ".." + shortNumber(hi); }

double parseNumber(const std::string& text, const std::string& option, double lo, double hi) {
  const auto v = finiteNumber(text);
  if (!v || *v < lo || *v > hi) throw UsageError{option + " takes a number in " + rangeText(lo, hi) + ", not '" + text + "'"};
  return *v;
}

long parseInteger(const std::string& text, const std::string& option, long lo, long hi) {
  long v = 0;
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const auto [end, error] = std::from_chars(begin, text.data() + text.size(), v);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw UsageError{option + " takes a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not '" + text +
                     "'"};
  return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option, double lo, double hi) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto v = finiteNumber(part);
    if (!v || *v < lo || *v > hi)
      throw UsageError{option + " takes comma-separated numbers in " + rangeText(lo, hi) + ", not '" + part + "'"};
    out.push_back(*v);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& option, double lo, double hi) {
  std::vector<double> out;
  try {
    out = parseNumberList(text, option, lo, hi);
  } catch (const UsageError&) {
    out.clear();
  }
  if (out.size() != count)
    throw UsageError{option + " takes " + std::to_string(count) + " comma-separated numbers in " + rangeText(lo, hi) + ", not '" +
                     text + "'"};
  return out;
}

ImageSize parseSize(const std::string& text, const std::string& option, int lo, int hi, bool squareAllowed) {
  const std::size_t x = text.find('x');
  const std::string form = squareAllowed ? "N or WxH" : "WxH";
  if (x == std::string::npos && !squareAllowed) throw UsageError{option + " takes WxH, not '" + text + "'"};
  try {
    ImageSize size;
    size.width = int(parseInteger(text.substr(0, x), option, lo, hi));
    size.height = x == std::string::npos ? size.width : int(parseInteger(text.substr(x + 1), option, lo, hi));
    return size;
  } catch (const UsageError&) {
    throw UsageError{option + " takes " + form + " with whole numbers in " + std::to_string(lo) + ".." + std::to_string(hi) +
                     ", not '" + text + "'"};
  }
}

} // namespace tv::cli
