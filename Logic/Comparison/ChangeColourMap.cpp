#include "Comparison/ChangeColourMap.h"

#include "Slicing/BitmapFont.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace tv {

glm::vec3 divergingColour(double t) {
  // Moreland's cool-warm map at five points (sRGB), linear in between.
  static const std::array<glm::vec3, 5> table = {glm::vec3(0.2298f, 0.2987f, 0.7537f), glm::vec3(0.5543f, 0.6901f, 0.9955f),
                                                  glm::vec3(0.8654f, 0.8654f, 0.8654f), glm::vec3(0.9567f, 0.5980f, 0.4773f),
                                                  glm::vec3(0.7057f, 0.0156f, 0.1502f)};
  if (!std::isfinite(t)) return table[2];
  const double x = (std::clamp(t, -1.0, 1.0) + 1.0) * 2.0; // 0..4
  const int i = std::min(3, int(std::floor(x)));
  return glm::mix(table[std::size_t(i)], table[std::size_t(i + 1)], float(x - i));
}

double niceChangeRange(double maxMm) {
  if (!(maxMm > 0) || !std::isfinite(maxMm)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(maxMm)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (maxMm <= f * power * (1 + 1e-9)) return f * power;
  return 10 * power;
}

std::string signedMmText(double mm) {
  char text[32];
  if (std::abs(mm) < 0.05) return "0 mm";
  std::snprintf(text, sizeof text, "%+.1f mm", mm);
  return text;
}

void drawChangeColourBar(RgbImage& image, double rangeMm) {
  // In the lower right corner, small: the surface fills the middle of the closeup.
  const int scale = image.height >= 600 ? 2 : 1;
  const int barWidth = 6 * scale, barHeight = std::max(20, image.height / 3);
  const int labelWidth = textWidth(signedMmText(rangeMm), scale);
  const int x0 = image.width - barWidth - labelWidth - 6 * scale, y0 = image.height - barHeight - 8 * scale;
  if (x0 < 0 || y0 < 8 * scale) return;
  for (int y = 0; y < barHeight; ++y) {
    const glm::vec3 c = divergingColour(1.0 - 2.0 * (y + 0.5) / barHeight);
    for (int x = 0; x < barWidth; ++x) {
      const std::size_t p = 3 * (std::size_t(y0 + y) * std::size_t(image.width) + std::size_t(x0 + x));
      for (int ch = 0; ch < 3; ++ch) image.rgb[p + std::size_t(ch)] = std::uint8_t(std::lround(255.0 * c[ch]));
    }
  }
  const int tx = x0 + barWidth + 3 * scale, half = kGlyphHeight * scale / 2;
  drawText(image, tx, y0 - half, signedMmText(rangeMm), scale);
  drawText(image, tx, y0 + barHeight / 2 - half, signedMmText(0), scale);
  drawText(image, tx, y0 + barHeight - half, signedMmText(-rangeMm), scale);
}

} // namespace tv
