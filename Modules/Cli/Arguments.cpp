#include "Arguments.h"

#include <stdexcept>

namespace tv::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      if (valued.count(a)) {
        if (i + 1 >= argc) throw UsageError{"option " + a + " needs a value"};
        values_[a] = argv[++i];
        repeated_[a].push_back(values_[a]);
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else {
        throw UsageError{"unknown option " + a};
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  auto it = repeated_.find(name);
  return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

double parseNumber(const std::string& text, const std::string& option) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw UsageError{option + " takes a number, not '" + text + "'"};
  }
}

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      std::size_t used = 0;
      out.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      out.clear();
      break;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) throw UsageError{option + " takes " + std::to_string(count) + " comma-separated numbers"};
  return out;
}

} // namespace tv::cli
