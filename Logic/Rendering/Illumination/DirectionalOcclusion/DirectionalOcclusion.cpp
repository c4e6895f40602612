#include "Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.h"

namespace tv {

SlicingPlan directionalOcclusionPlan(const RenderRequest& r) {
  const glm::dvec3 toEye = -r.camera.forward();
  return occlusionPlan(r.directionalOcclusion, toEye, toEye); // the light is at the camera
}

} // namespace tv
