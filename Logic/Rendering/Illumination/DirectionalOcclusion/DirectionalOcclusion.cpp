#include "Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.h"

namespace tv {

SlicingPlan directionalOcclusionPlan(const RenderRequest& r) {
  SlicingPlan plan;
  plan.sliceNormal = plan.toLight = -r.camera.forward();
  const OcclusionSettings& s = r.directionalOcclusion;
  plan.slices = s.slices;
  plan.bufferSize = s.bufferSize;
  plan.coneAngleDeg = s.coneAngleDeg;
  plan.coneLengthMm = s.coneLengthMm;
  plan.coneSamples = s.samples;
  plan.phong = false;
  return plan;
}

} // namespace tv
