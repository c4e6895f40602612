#include "Rendering/Shading/BlinnPhong.h"

#include <cmath>

namespace tv {

std::vector<ShadingLight> worldLights(const std::vector<RenderLight>& lights, const Camera& camera) {
  std::vector<ShadingLight> out;
  const glm::dvec3 back = -camera.forward(), right = camera.right(), up = camera.trueUp();
  for (const RenderLight& l : lights) {
    const double az = glm::radians(l.azimuthDeg), el = glm::radians(l.elevationDeg);
    const glm::dvec3 toLight = l.fixedInWorld ? l.worldToLight
                                              : back * (std::cos(el) * std::cos(az)) + right * (std::cos(el) * std::sin(az)) +
                                                    up * std::sin(el);
    out.push_back({glm::vec3(glm::normalize(toLight)), glm::vec3(l.color * l.intensity)});
  }
  return out;
}

namespace {
/// x^e, by squaring when e is a whole number (the usual case), else std::pow.
inline float power(float x, double e) {
  const int n = int(e);
  if (double(n) != e || n < 0 || n > 1024) return std::pow(x, float(e));
  float result = 1.f;
  for (int bits = n; bits; bits >>= 1, x *= x)
    if (bits & 1) result *= x;
  return result;
}
} // namespace

glm::vec3 shadeBlinnPhong(const glm::vec3& albedo, const glm::vec3& gradient, const glm::vec3& toEye,
                          const std::vector<ShadingLight>& lights, const BlinnPhongSettings& s, const glm::vec3& lightReaching) {
  glm::vec3 result = albedo * float(s.ambient);
  const float length = glm::length(gradient);
  if (!(length > 1e-6f)) return result; // homogeneous: no surface to light
  glm::vec3 n = -gradient / length;
  if (glm::dot(n, toEye) < 0.f) n = -n; // light the side facing the viewer
  for (const ShadingLight& l : lights) {
    const float diffuse = std::max(0.f, glm::dot(n, l.toLight));
    const glm::vec3 h = glm::normalize(l.toLight + toEye);
    const float specular = diffuse > 0.f ? power(std::max(0.f, glm::dot(n, h)), s.shininess) : 0.f;
    result += (albedo * float(s.diffuse) * diffuse + glm::vec3(float(s.specular) * specular)) * l.color * lightReaching;
  }
  return result;
}

} // namespace tv
