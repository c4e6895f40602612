#pragma once
/// Blinn-Phong shading of a volume sample (thesis 3.1). The normal is the negated,
/// normalised opacity gradient; a zero gradient gives ambient light only (never NaN).
#include "Rendering/RenderRequest.h"

#include <glm/glm.hpp>

#include <vector>

namespace tv {

struct ShadingLight {
  glm::vec3 toLight; ///< unit, world
  glm::vec3 color;   ///< colour times intensity
};

/// Lights in world space for a camera.
std::vector<ShadingLight> worldLights(const std::vector<RenderLight>& lights, const Camera& camera);

/// `lightReaching` scales the direct (diffuse and specular) light per channel: 1 unshadowed,
/// from a light volume or light buffer otherwise.
glm::vec3 shadeBlinnPhong(const glm::vec3& albedo, const glm::vec3& gradient, const glm::vec3& toEye,
                          const std::vector<ShadingLight>& lights, const BlinnPhongSettings& s, const glm::vec3& lightReaching = glm::vec3(1.f));

} // namespace tv
