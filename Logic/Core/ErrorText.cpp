#include "Core/ErrorText.h"

#include <cstdio>
#include <regex>

namespace tv {

std::string oneLine(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else out += char(c);
  }
  return out;
}

std::string withoutSourceLocation(const std::string& text) {
  static const std::regex location(R"([^\s:]+\.(h|hxx|txx|cxx|cpp):[0-9]+:\s*)");
  static const std::regex owner(R"(ITK ERROR: ([A-Za-z0-9_:]+\(0x[0-9a-fA-F]+\): )?)");
  return std::regex_replace(std::regex_replace(text, location, ""), owner, "");
}

} // namespace tv
