#include "ImageConversion.h"

#include "Rendering/VolumeRenderer.h"

#include <cstring>

namespace tv {

QImage toQImage(const RgbImage& image) {
  QImage out(image.width, image.height, QImage::Format_RGB888);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(out.scanLine(y), image.rgb.data() + std::size_t(y) * std::size_t(image.width) * 3, std::size_t(image.width) * 3);
  return out;
}

QImage toQImage(const RenderResult& image, const glm::vec3& background) {
  return toQImage(RgbImage{image.width, image.height, toSrgb8(image, background)});
}

} // namespace tv
