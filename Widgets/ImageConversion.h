#pragma once
/// Logic images to QImage (a deep copy, so the QImage outlives the render).
#include "IO/PngIO.h"
#include "Rendering/RenderResult.h"

#include <QImage>

namespace tv {

QImage toQImage(const RgbImage& image);
/// sRGB over a background colour.
QImage toQImage(const RenderResult& image, const glm::vec3& background = glm::vec3(0.f));

} // namespace tv
