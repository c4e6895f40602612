#include "Slicing/SliceAnnotation.h"

#include "Slicing/BitmapFont.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tv {

char patientDirectionLetter(const glm::dvec3& v) {
  const glm::dvec3 a = glm::abs(v);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  static const char positive[3] = {'L', 'P', 'S'}, negative[3] = {'R', 'A', 'I'};
  return v[axis] >= 0 ? positive[axis] : negative[axis];
}

SliceAnnotation annotateSlice(const PatientSliceGrid& grid) {
  SliceAnnotation a;
  a.left = patientDirectionLetter(-grid.right);
  a.right = patientDirectionLetter(grid.right);
  a.top = patientDirectionLetter(-grid.down);
  a.bottom = patientDirectionLetter(grid.down);
  // Named by direction rather than signed, so the text means the same in LPS and RAS eyes.
  const glm::dvec3 n = grid.normal();
  char text[64];
  std::snprintf(text, sizeof text, "%c %.1f MM", patientDirectionLetter(grid.position >= 0 ? n : -n), std::abs(grid.position));
  a.position = text;
  std::snprintf(text, sizeof text, "%d/%d", grid.sliceIndex() + 1, grid.sliceCount);
  a.slice = text;
  // The longest 1-2-5 length within a quarter of the image width.
  const double quarter = 0.25 * grid.width * grid.pixelSpacing;
  a.scaleBarMm = 1;
  for (double decade = 1; decade <= 1e4; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= quarter) a.scaleBarMm = m * decade;
  a.scaleBarPixels = a.scaleBarMm / grid.pixelSpacing;
  return a;
}

void drawSliceAnnotation(RgbImage& image, const SliceAnnotation& a) {
  const int scale = std::max(1, std::min(image.width, image.height) / 300 + 1);
  const int glyphH = kGlyphHeight * scale, margin = 2 * scale, line = (kGlyphHeight + 2) * scale;
  auto letter = [&](char c, int x, int y) { drawText(image, x, y, std::string(1, c), scale); };
  const int glyphW = textWidth("M", scale);
  letter(a.left, margin, (image.height - glyphH) / 2);
  letter(a.right, image.width - margin - glyphW, (image.height - glyphH) / 2);
  letter(a.top, (image.width - glyphW) / 2, margin);
  letter(a.bottom, (image.width - glyphW) / 2, image.height - margin - glyphH);
  // Below the top letter's row, so a narrow image does not run the text into the letter.
  drawText(image, margin, margin + line, a.position, scale);
  drawText(image, margin, margin + 2 * line, a.slice, scale);
  // Scale bar: a white bar with a dark edge, its length written above it.
  const int bar = int(std::lround(a.scaleBarPixels)), y = image.height - margin - 2 * scale;
  for (int dy = -1; dy <= scale; ++dy)
    for (int x = margin - 1; x <= margin + bar; ++x) {
      if (x < 0 || y + dy < 0 || x >= image.width || y + dy >= image.height) continue;
      const bool edge = dy < 0 || dy == scale || x < margin || x == margin + bar;
      std::memset(&image.rgb[(std::size_t(y + dy) * std::size_t(image.width) + std::size_t(x)) * 3], edge ? 0 : 255, 3);
    }
  char label[32];
  std::snprintf(label, sizeof label, "%g MM", a.scaleBarMm);
  drawText(image, margin, y - 2 * scale - glyphH, label, scale);
}

} // namespace tv
