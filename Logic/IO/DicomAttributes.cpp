#include "IO/DicomAttributes.h"

#include <dcmtk/dcmdata/dcsequen.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <ctime>

namespace tv::dicom {

namespace {

/// Length of the valid UTF-8 sequence starting at s[i], 0 if none (overlong forms, surrogates
/// and code points past U+10FFFF are invalid).
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  if (c == 0xE0 && byte(i + 1) < 0xA0) return 0; // overlong
  if (c == 0xED && byte(i + 1) >= 0xA0) return 0; // surrogate
  if (c == 0xF0 && byte(i + 1) < 0x90) return 0; // overlong
  if (c == 0xF4 && byte(i + 1) >= 0x90) return 0; // beyond U+10FFFF
  return n;
}

} // namespace

std::string validUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n > 0) {
      out.append(text, i, n);
      i += n;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned char>(text[i]));
      out += escaped;
      ++i;
    }
  }
  return out;
}

std::string getString(DcmItem& item, const DcmTagKey& tag, const std::string& fallback) {
  OFString value;
  if (item.findAndGetOFStringArray(tag, value).good()) {
    std::string s(value.c_str(), value.length());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    return validUtf8(s);
  }
  return fallback;
}

std::string getShortString(DcmItem& item, const DcmTagKey& tag, std::uint32_t maxBytes) {
  DcmElement* element = nullptr;
  if (item.findAndGetElement(tag, element).bad() || !element || element->getLengthField() > maxBytes) return "";
  return getString(item, tag);
}

std::string decimalText(double v) {
  char buffer[32];
  for (int precision = 10; precision > 0; --precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strlen(buffer) <= 16) break;
  }
  return buffer;
}

std::optional<double> getDouble(DcmItem& item, const DcmTagKey& tag, unsigned long pos) {
  Float64 value = 0;
  if (item.findAndGetFloat64(tag, value, pos).good() && std::isfinite(value)) return value;
  return std::nullopt;
}

std::optional<long> getInt(DcmItem& item, const DcmTagKey& tag) {
  Sint32 s = 0;
  if (item.findAndGetSint32(tag, s).good()) return s;
  Uint16 u16 = 0;
  if (item.findAndGetUint16(tag, u16).good()) return u16;
  Sint16 s16 = 0;
  if (item.findAndGetSint16(tag, s16).good()) return s16;
  Uint32 u32 = 0;
  if (item.findAndGetUint32(tag, u32).good()) return long(u32);
  // IS attributes (e.g. NumberOfFrames, EchoNumbers) are strings.
  OFString text;
  if (item.findAndGetOFString(tag, text).good() && !text.empty()) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end != text.c_str()) return v;
  }
  return std::nullopt;
}

std::vector<double> getDoubles(DcmItem& item, const DcmTagKey& tag) {
  std::vector<double> out;
  DcmElement* element = nullptr;
  if (item.findAndGetElement(tag, element).bad() || !element) return out;
  const unsigned long n = element->getVM();
  for (unsigned long i = 0; i < n; ++i) {
    Float64 v = 0;
    if (element->getFloat64(v, i).bad()) return {};
    out.push_back(v);
  }
  return out;
}

DcmItem* itemAt(DcmItem& item, const DcmTagKey& sequence, unsigned long index) {
  DcmItem* out = nullptr;
  if (item.findAndGetSequenceItem(sequence, out, long(index)).good()) return out;
  return nullptr;
}

DcmItem* firstItem(DcmItem& item, const DcmTagKey& sequence) { return itemAt(item, sequence, 0); }

std::optional<double> secondsOf(const std::string& date, const std::string& time) {
  if (time.size() < 4) return std::nullopt;
  auto digits = [](const std::string& s, size_t pos, size_t n) -> int {
    if (pos + n > s.size()) return 0;
    return std::atoi(s.substr(pos, n).c_str());
  };
  double seconds = digits(time, 0, 2) * 3600.0 + digits(time, 2, 2) * 60.0;
  if (time.size() >= 6) seconds += std::atof(time.substr(4).c_str());
  if (date.size() >= 8) {
    std::tm tm{};
    tm.tm_year = digits(date, 0, 4) - 1900;
    tm.tm_mon = digits(date, 4, 2) - 1;
    tm.tm_mday = digits(date, 6, 2);
    seconds += double(timegm(&tm));
  }
  return seconds;
}

} // namespace tv::dicom
