#include "Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.h"

#include "Rendering/Shading/BlinnPhong.h"

#include <cmath>
#include <sstream>

namespace tv {

SlicingPlan multidirectionalOcclusionPlan(const RenderRequest& r, std::string* note) {
  const glm::dvec3 toEye = -r.camera.forward();
  glm::dvec3 toLight = glm::dvec3(worldLights(r.lights, r.camera).at(0).toLight);
  const double angle = glm::degrees(std::acos(std::clamp(glm::dot(toEye, toLight), -1.0, 1.0)));
  if (angle > kMaxLightAngleDeg) {
    // Rotate the light toward the viewer within their common plane (any plane when opposite).
    glm::dvec3 side = toLight - glm::dot(toLight, toEye) * toEye;
    if (glm::length(side) < 1e-9) side = r.camera.trueUp();
    side = glm::normalize(side);
    const double limit = glm::radians(kMaxLightAngleDeg);
    toLight = std::cos(limit) * toEye + std::sin(limit) * side;
    if (note) {
      std::ostringstream text;
      text.precision(3);
      text << "multidirectional occlusion: light " << angle << " deg from the view direction clamped to " << kMaxLightAngleDeg
           << " deg (the model lights the hemisphere facing the viewer)";
      *note = text.str();
    }
  }
  return occlusionPlan(r.multidirectionalOcclusion, toEye, toLight);
}

} // namespace tv
