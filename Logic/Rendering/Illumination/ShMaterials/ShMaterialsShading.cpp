#include "Rendering/Illumination/ShMaterials/ShMaterialsShading.h"

#include <algorithm>

namespace tv {

glm::vec3 ShMaterialsFrame::shade(const glm::vec3& rgb, float value, const glm::vec3& q, const glm::vec3& worldGradient,
                                  const glm::vec3& rayDirection) const {
  const float norm = glm::length(worldGradient);
  const glm::vec3 toEye = -rayDirection;
  // Homogeneous material (no gradient) faces the viewer.
  const glm::vec3 normal = norm > 1e-6f ? -worldGradient / norm : toEye;
  const glm::vec3 lookup = q + lookupDistanceMm * (worldToIndex * normal);
  const glm::vec3 reaching = glm::max(glm::vec3(0.f), environment->integrate(lookup, probe)) * inversePower;
  const ProjectedMaterial& m = (*materials)[materials->size() == 1 ? 0 : std::size_t(materialAt(*materials, value))];
  glm::vec3 axis = normal;
  if (m.axis == LobeAxis::Mirror) axis = 2.f * glm::dot(normal, toEye) * normal - toEye;
  else if (m.axis == LobeAxis::View) axis = rayDirection;
  const sh::Coefficients y = sh::evaluate(glm::dvec3(axis));
  glm::vec3 local(0.f);
  for (int l = 0; l < bands; ++l)
    for (int k = l * l; k < (l + 1) * (l + 1); ++k) {
      const float w = m.band[std::size_t(l)] * float(y[std::size_t(k)]);
      local += w * glm::vec3(probe[0][std::size_t(k)], probe[1][std::size_t(k)], probe[2][std::size_t(k)]);
    }
  return rgb * m.albedo * glm::max(glm::vec3(0.f), local) * reaching;
}

} // namespace tv
