#include "Rendering/Illumination/Models.h"

#include "Core/Error.h"
#include "Rendering/Shading/BlinnPhong.h"

namespace tv {

const std::vector<ModelDescriptor>& illuminationModels() {
#define TV_LIST_MODEL(function) function(),
  static const std::vector<ModelDescriptor> all = {TV_ILLUMINATION_MODELS(TV_LIST_MODEL)};
#undef TV_LIST_MODEL
  return all;
}

const ModelDescriptor& modelInfo(IlluminationModel model) {
  for (const ModelDescriptor& m : illuminationModels())
    if (m.model == model) return m;
  throw std::logic_error("illumination model " + std::to_string(int(model)) + " is not registered (Models.h)");
}

std::optional<IlluminationModel> modelByName(const std::string& name) {
  for (const ModelDescriptor& m : illuminationModels())
    if (name == m.name) return m.model;
  return std::nullopt;
}

std::string modelNames() {
  std::string names;
  for (const ModelDescriptor& m : illuminationModels()) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

std::vector<RenderLight> lightsFor(IlluminationModel model, std::vector<RenderLight> lights, const Camera& reference) {
  if (!modelInfo(model).lightFixedInWorld) return lights;
  for (RenderLight& l : lights) {
    if (l.fixedInWorld) continue;
    l.worldToLight = glm::dvec3(worldLights({l}, reference).at(0).toLight);
    l.fixedInWorld = true;
  }
  return lights;
}

} // namespace tv
