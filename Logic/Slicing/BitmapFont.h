#pragma once
/// A tiny 5x7 bitmap font for the annotations burnt into headless PNGs (orientation letters,
/// positions, scale bars). By hand because Logic has no Qt and VTK's text rendering needs a
/// render window (OpenGL), which the CLI must work without (and Logic has no font rasteriser:
/// FreeType would be a new dependency for a few labels). Glyphs: all of printable ASCII
/// (32-126); any other character draws as a blank.
#include "IO/PngIO.h"

#include <array>
#include <cstdint>
#include <string>

namespace tv {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

/// Width in pixels of `text` at `scale` (each glyph cell is 6 x 8 scaled pixels).
int textWidth(const std::string& text, int scale = 1);
/// Draws `text` with its top-left at (x, y), clipped to the image, in `rgb` with a one-pixel
/// dark shadow so it stays legible over any grey.
void drawText(RgbImage& image, int x, int y, const std::string& text, int scale = 1, const std::array<std::uint8_t, 3>& rgb = {255, 255, 255});
/// The same without the shadow (on a plain light background, as the accuracy plot's).
void drawPlainText(RgbImage& image, int x, int y, const std::string& text, int scale = 1, const std::array<std::uint8_t, 3>& rgb = {0, 0, 0});
/// Whether `c` has a glyph.
bool hasGlyph(char c);

} // namespace tv
