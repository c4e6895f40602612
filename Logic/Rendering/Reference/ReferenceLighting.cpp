#include "Rendering/Reference/ReferenceLighting.h"

#include "Core/Error.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceKernel.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tv::reference {

glm::dvec3 toLightOf(const RenderRequest& r) {
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  return lights.empty() ? -r.camera.forward() : glm::dvec3(lights.front().toLight);
}

LightDefinition coneVisibility(const glm::dvec3& axis, const OcclusionSettings& s) {
  LightDefinition d;
  d.integral = LightIntegral::Cone;
  d.axis = axis;
  d.cosHalfAngle = std::cos(glm::radians(std::clamp(s.coneAngleDeg, 0.0, 89.0)));
  d.lengthMm = s.coneLengthMm;
  return d;
}

LightDefinition lightDefinition(const RenderRequest& r) {
  const ModelDescriptor& model = modelInfo(r.model);
  if (!model.reference)
    throw InputError(model.name, model.resolve ? "no brute-force reference: resolve it to a model first" : "no brute-force reference for this model yet");
  return model.reference(r);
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
