#include "Rendering/Illumination/HalfAngle/HalfAngle.h"

#include "Rendering/Shading/BlinnPhong.h"

namespace tv {

SlicingPlan halfAnglePlan(const RenderRequest& r) {
  const glm::dvec3 toEye = -r.camera.forward();
  const glm::dvec3 toLight = glm::dvec3(worldLights(r.lights, r.camera).at(0).toLight);
  SlicingPlan plan;
  // Both sums are far from zero: |toEye + toLight| >= sqrt(2) when the angle is at most 90
  // degrees, |toLight - toEye| > sqrt(2) otherwise; the light is never parallel to a slice.
  plan.sliceNormal = glm::dot(toEye, toLight) >= 0.0 ? glm::normalize(toEye + toLight) : glm::normalize(toLight - toEye);
  plan.toLight = toLight;
  plan.slices = r.halfAngle.slices;
  plan.bufferSize = r.halfAngle.lightBufferSize;
  plan.coneAngleDeg = r.halfAngle.scatteringConeDeg;
  plan.coneLengthMm = r.halfAngle.scatteringLengthMm;
  plan.coneSamples = r.halfAngle.scatteringConeDeg > 0 ? r.halfAngle.scatteringSamples : 1;
  plan.phong = true;
  return plan;
}

} // namespace tv
