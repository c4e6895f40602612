#include "Arguments.h"

namespace tv::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      if (valued.count(a)) {
        if (i + 1 >= argc) throw UsageError{"option " + a + " needs a value"};
        values_[a] = argv[++i];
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

} // namespace tv::cli
