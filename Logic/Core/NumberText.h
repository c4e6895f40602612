#pragma once
/// A number as messages show it: "%g" (6 significant digits, no trailing zeros, "nan"/"inf"
/// spelled out), shared by every error and listing that names a value.
#include <cstdio>
#include <string>

namespace tv {

inline std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

} // namespace tv
