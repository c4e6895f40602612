#include "Rendering/Illumination/ShMaterials/RgbeImage.h"

#include "Core/Error.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace tv {

namespace {

/// The RGBE pixel as linear RGB (Ward's convention: mantissa * 2^(e - 136), e = 0 is black).
void decode(const unsigned char* p, float* out) {
  if (p[3] == 0) {
    out[0] = out[1] = out[2] = 0.f;
    return;
  }
  const float f = std::ldexp(1.f, int(p[3]) - (128 + 8));
  for (int c = 0; c < 3; ++c) out[c] = float(p[c]) * f;
}

} // namespace

RgbeImage RgbeImage::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return parse(bytes.str(), path);
}

RgbeImage RgbeImage::parse(const std::string& bytes, const std::string& source) {
  std::size_t at = 0;
  auto line = [&](std::string& text) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos || end - at > 4096) return false;
    text = bytes.substr(at, end - at);
    at = end + 1;
    return true;
  };
  std::string text;
  if (!line(text) || (text.rfind("#?RADIANCE", 0) != 0 && text.rfind("#?RGBE", 0) != 0))
    throw InputError(source, "not a Radiance .hdr image (no #?RADIANCE header)");
  for (;;) {
    if (!line(text)) throw InputError(source, "corrupt .hdr: the header does not end");
    if (text.empty()) break;
    if (text.rfind("FORMAT=", 0) == 0) {
      if (text != "FORMAT=32-bit_rle_rgbe") throw InputError(source, "unsupported .hdr " + text + " (only 32-bit_rle_rgbe)");
    }
  }
  if (!line(text)) throw InputError(source, "corrupt .hdr: no resolution line");
  RgbeImage image;
  char ySign = 0, xSign = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%cY %d %cX %d %c", &ySign, &image.height, &xSign, &image.width, &extra) != 4 || ySign != '-' ||
      xSign != '+')
    throw InputError(source, "unsupported .hdr resolution line \"" + text + "\" (only -Y H +X W)");
  if (image.width < 1 || image.height < 1 || image.width > 65536 || image.height > 65536)
    throw InputError(source, "corrupt .hdr: image size " + std::to_string(image.width) + " x " + std::to_string(image.height));
  const std::size_t w = std::size_t(image.width);
  image.rgb.resize(w * std::size_t(image.height) * 3);
  std::vector<unsigned char> row(w * 4);
  auto byte = [&](int y) -> unsigned char {
    if (at >= bytes.size()) throw InputError(source, "corrupt .hdr: pixel data ends at row " + std::to_string(y) + " of " + std::to_string(image.height));
    return static_cast<unsigned char>(bytes[at++]);
  };
  for (int y = 0; y < image.height; ++y) {
    const bool adaptive = image.width >= 8 && image.width <= 32767 && at + 4 <= bytes.size() && bytes[at] == 2 && bytes[at + 1] == 2 &&
                          (static_cast<unsigned char>(bytes[at + 2]) & 0x80) == 0;
    if (adaptive) {
      at += 2;
      const int declared = (int(byte(y)) << 8) | int(byte(y));
      if (declared != image.width) throw InputError(source, "corrupt .hdr: row " + std::to_string(y) + " declares width " + std::to_string(declared));
      // Four planes (R, G, B, E), each as runs (count > 128: count - 128 copies) and literals.
      for (int c = 0; c < 4; ++c)
        for (std::size_t x = 0; x < w;) {
          int count = byte(y);
          const bool run = count > 128;
          if (run) count -= 128;
          if (count == 0 || x + std::size_t(count) > w) throw InputError(source, "corrupt .hdr: bad run length in row " + std::to_string(y));
          const unsigned char value = run ? byte(y) : 0;
          for (int n = 0; n < count; ++n, ++x) row[x * 4 + std::size_t(c)] = run ? value : byte(y);
        }
    } else {
      for (std::size_t x = 0; x < w * 4; ++x) row[x] = byte(y);
    }
    for (std::size_t x = 0; x < w; ++x) decode(&row[x * 4], &image.rgb[(std::size_t(y) * w + x) * 3]);
  }
  return image;
}

} // namespace tv
