#pragma once
/// Blinn-Phong shading of a volume sample (thesis 3.1). The normal is the negated,
/// normalised opacity gradient; a zero gradient gives ambient light only (never NaN).
#include "Core/Inline.h"
#include "Rendering/RenderRequest.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tv {

struct ShadingLight {
  glm::vec3 toLight; ///< unit, world
  glm::vec3 color;   ///< colour times intensity
};

/// Lights in world space for a camera.
std::vector<ShadingLight> worldLights(const std::vector<RenderLight>& lights, const Camera& camera);

/// x^e for e >= 0: by squaring when e is a whole number up to 1024 (the usual case), else std::pow.
TV_INLINE float shininessPower(float x, double e) {
  const int n = int(e);
  if (double(n) != e || n < 0 || n > 1024) return std::pow(x, float(e));
  float result = 1.f;
  for (int bits = n; bits; bits >>= 1, x *= x)
    if (bits & 1) result *= x;
  return result;
}

/// The shading of one sample, inline for the per-sample loops. `lightReaching` scales the
/// direct (diffuse and specular) light per channel.
TV_INLINE glm::vec3 blinnPhong(const glm::vec3& albedo, const glm::vec3& gradient, const glm::vec3& toEye, const ShadingLight* lights,
                               std::size_t lightCount, const BlinnPhongSettings& s, const glm::vec3& lightReaching) {
  glm::vec3 result = albedo * float(s.ambient);
  const float length2 = glm::dot(gradient, gradient);
  if (!(length2 > 1e-12f)) return result; // homogeneous: no surface to light
  glm::vec3 n = gradient * (-1.f / std::sqrt(length2));
  if (glm::dot(n, toEye) < 0.f) n = -n; // light the side facing the viewer
  for (std::size_t i = 0; i < lightCount; ++i) {
    const ShadingLight& l = lights[i];
    const float diffuse = std::max(0.f, glm::dot(n, l.toLight));
    if (!(diffuse > 0.f)) continue; // the light is behind the surface: no diffuse, no specular
    const glm::vec3 h = glm::normalize(l.toLight + toEye);
    const float specular = shininessPower(std::max(0.f, glm::dot(n, h)), s.shininess);
    result += (albedo * float(s.diffuse) * diffuse + glm::vec3(float(s.specular) * specular)) * l.color * lightReaching;
  }
  return result;
}

/// `lightReaching` scales the direct (diffuse and specular) light per channel: 1 unshadowed,
/// from a light volume or light buffer otherwise.
/// Inline: called per sample in the slice models' view pass, where an out-of-line call spilled
/// the loop's state and ran without the pass's FMA (perf: 2.4 % of a half-angle frame).
TV_INLINE glm::vec3 shadeBlinnPhong(const glm::vec3& albedo, const glm::vec3& gradient, const glm::vec3& toEye,
                                    const std::vector<ShadingLight>& lights, const BlinnPhongSettings& s,
                                    const glm::vec3& lightReaching = glm::vec3(1.f)) {
  return blinnPhong(albedo, gradient, toEye, lights.data(), lights.size(), s, lightReaching);
}

} // namespace tv
