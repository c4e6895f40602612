#pragma once
/// Opacity correction and front-to-back compositing (thesis eq. 2.7 and 2.9).
#include "Core/Inline.h"

#include <glm/glm.hpp>

#include <cmath>

namespace tv {

/// Opacity of a ray segment of `stepMm` for an opacity `alphaPerMm` given per 1 mm:
///   1 - (1 - alpha)^(step / 1 mm)
/// written as -expm1(step * log1p(-alpha)) so it stays exact as alpha -> 1 and step -> 0
/// (the naive pow form loses all digits of 1 - alpha and of small steps).
inline float correctedOpacity(float alphaPerMm, float stepMm) {
  if (alphaPerMm <= 0.f) return 0.f;
  if (alphaPerMm >= 1.f) return 1.f;
  return float(-std::expm1(double(stepMm) * std::log1p(-double(alphaPerMm))));
}

/// Front-to-back: accumulated (premultiplied rgb, alpha) plus a sample of straight colour
/// `rgb` and segment opacity `alpha`.
TV_INLINE void compositeFrontToBack(glm::vec4& accumulated, const glm::vec3& rgb, float alpha) {
  const float weight = (1.f - accumulated.a) * alpha;
  accumulated.r += weight * rgb.r;
  accumulated.g += weight * rgb.g;
  accumulated.b += weight * rgb.b;
  accumulated.a += weight;
}

} // namespace tv
