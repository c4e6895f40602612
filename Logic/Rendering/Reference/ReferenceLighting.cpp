#include "Rendering/Reference/ReferenceLighting.h"

#include "Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.h"
#include "Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.h"
#include "Rendering/Reference/ReferenceKernel.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tv::reference {

LightDefinition lightDefinition(const RenderRequest& r) {
  LightDefinition d;
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  const glm::dvec3 toLight = lights.empty() ? -r.camera.forward() : glm::dvec3(lights.front().toLight);
  switch (r.model) {
  case IlluminationModel::None: break;
  case IlluminationModel::Phong: d.blinnPhong = true; break;
  case IlluminationModel::ShadowVolume:
  case IlluminationModel::HalfAngle:
    d.integral = LightIntegral::LightRay;
    d.axis = toLight;
    d.blinnPhong = true;
    d.opacityGradient = r.model == IlluminationModel::HalfAngle; // as the slice renderer shades
    break;
  case IlluminationModel::DirectionalOcclusion:
  case IlluminationModel::MultidirectionalOcclusion: {
    const bool directional = r.model == IlluminationModel::DirectionalOcclusion;
    const OcclusionSettings& s = directional ? r.directionalOcclusion : r.multidirectionalOcclusion;
    // The models' own light direction (the camera; or the light, clamped toward the viewer).
    d.axis = directional ? directionalOcclusionPlan(r).toLight : multidirectionalOcclusionPlan(r, nullptr).toLight;
    d.integral = LightIntegral::Cone;
    d.cosHalfAngle = std::cos(glm::radians(std::clamp(s.coneAngleDeg, 0.0, 89.0)));
    d.lengthMm = s.coneLengthMm;
    break;
  }
  case IlluminationModel::SphericalHarmonics:
    d.integral = LightIntegral::DiskAndSphere;
    d.axis = toLight;
    d.cosHalfAngle = std::cos(glm::radians(r.sphericalHarmonics.lightRadiusDeg));
    d.lengthMm = r.sphericalHarmonics.rayLengthMm;
    d.ambient = r.phong.ambient;
    break;
  case IlluminationModel::AmbientOcclusion:
    d.integral = LightIntegral::Sphere;
    d.lengthMm = r.ambientOcclusion.radiusMm;
    break;
  case IlluminationModel::ShMaterials: break; // no reference for materials and probes yet: its truth rows compare with unlit
  case IlluminationModel::Auto: throw std::logic_error("reference: resolve 'auto' to a model first");
  }
  return d;
}

TransferFunctionTable referenceTable(const RenderRequest& r) {
  return std::visit(
      [&](auto* image) {
        const auto [a, b] = std::minmax_element(image->voxels.begin(), image->voxels.end());
        return TransferFunctionTable::build(r.transferFunction, double(*a), double(*b));
      },
      r.volume);
}

double referenceLight(const RenderRequest& r, const glm::dvec3& indexPoint, const ReferenceSettings& s, std::uint64_t stream) {
  const TransferFunctionTable table = referenceTable(r);
  const LightDefinition light = lightDefinition(r);
  return std::visit([&](auto* image) { return ReferenceKernel(*image, table, light, s).light(indexPoint, stream); }, r.volume);
}

} // namespace tv::reference
