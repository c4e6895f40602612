#include "Slicing/BitmapFont.h"

#include <array>
#include <cstring>

namespace tv {

namespace {

struct Glyph {
  char c;
  std::array<const char*, kGlyphHeight> rows;
};

// clang-format off
const Glyph kGlyphs[] = {
  {'0', {"01110", "10001", "10011", "10101", "11001", "10001", "01110"}},
  {'1', {"00100", "01100", "00100", "00100", "00100", "00100", "01110"}},
  {'2', {"01110", "10001", "00001", "00010", "00100", "01000", "11111"}},
  {'3', {"11111", "00010", "00100", "00010", "00001", "10001", "01110"}},
  {'4', {"00010", "00110", "01010", "10010", "11111", "00010", "00010"}},
  {'5', {"11111", "10000", "11110", "00001", "00001", "10001", "01110"}},
  {'6', {"00110", "01000", "10000", "11110", "10001", "10001", "01110"}},
  {'7', {"11111", "00001", "00010", "00100", "01000", "01000", "01000"}},
  {'8', {"01110", "10001", "10001", "01110", "10001", "10001", "01110"}},
  {'9', {"01110", "10001", "10001", "01111", "00001", "00010", "01100"}},
  {'.', {"00000", "00000", "00000", "00000", "00000", "01100", "01100"}},
  {'-', {"00000", "00000", "00000", "11111", "00000", "00000", "00000"}},
  {'/', {"00000", "00001", "00010", "00100", "01000", "10000", "00000"}},
  {'R', {"11110", "10001", "10001", "11110", "10100", "10010", "10001"}},
  {'L', {"10000", "10000", "10000", "10000", "10000", "10000", "11111"}},
  {'A', {"01110", "10001", "10001", "11111", "10001", "10001", "10001"}},
  {'P', {"11110", "10001", "10001", "11110", "10000", "10000", "10000"}},
  {'S', {"01111", "10000", "10000", "01110", "00001", "00001", "11110"}},
  {'I', {"01110", "00100", "00100", "00100", "00100", "00100", "01110"}},
  {'M', {"10001", "11011", "10101", "10101", "10001", "10001", "10001"}},
  // For the change closeup's colour bar (signed mm).
  {'+', {"00000", "00100", "00100", "11111", "00100", "00100", "00000"}},
  {'m', {"00000", "00000", "11010", "10101", "10101", "10101", "10101"}},
};
// clang-format on

const Glyph* glyphOf(char c) {
  for (const Glyph& g : kGlyphs)
    if (g.c == c) return &g;
  return nullptr;
}

void drawGlyphs(RgbImage& image, int x, int y, const std::string& text, int scale, const std::array<std::uint8_t, 3>& rgb) {
  for (std::size_t n = 0; n < text.size(); ++n) {
    const Glyph* g = glyphOf(text[n]);
    if (!g) continue;
    const int left = x + int(n) * (kGlyphWidth + 1) * scale;
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (g->rows[std::size_t(row)][col] != '1') continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) {
            const int px = left + col * scale + dx, py = y + row * scale + dy;
            if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
            std::memcpy(&image.rgb[(std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 3], rgb.data(), 3);
          }
      }
  }
}

} // namespace

int textWidth(const std::string& text, int scale) { return int(text.size()) * (kGlyphWidth + 1) * scale; }

void drawText(RgbImage& image, int x, int y, const std::string& text, int scale, const std::array<std::uint8_t, 3>& rgb) {
  drawGlyphs(image, x + 1, y + 1, text, scale, {0, 0, 0});
  drawGlyphs(image, x, y, text, scale, rgb);
}

} // namespace tv
