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

} // namespace tv
