#include "Rendering/Illumination/Models.h"

namespace tv {

const std::vector<ModelInfo>& illuminationModels() {
  static const std::vector<ModelInfo> all = {
      {IlluminationModel::None, "none", false, false, false},
      {IlluminationModel::Phong, "phong", false, true, false},
      {IlluminationModel::HalfAngle, "half-angle", true, false, true},
      {IlluminationModel::DirectionalOcclusion, "directional-occlusion", false, false, true},
      {IlluminationModel::MultidirectionalOcclusion, "multidirectional-occlusion", false, false, true},
      {IlluminationModel::ShadowVolume, "shadow-volume", false, true, false},
      {IlluminationModel::SphericalHarmonics, "spherical-harmonics", true, false, false},
      {IlluminationModel::AmbientOcclusion, "ambient-occlusion", true, false, false},
      {IlluminationModel::ShMaterials, "sh-materials", true, false, false},
      {IlluminationModel::Auto, "auto", false, false, false},
  };
  return all;
}

const ModelInfo& modelInfo(IlluminationModel model) {
  for (const ModelInfo& m : illuminationModels())
    if (m.model == model) return m;
  return illuminationModels().front();
}

std::optional<IlluminationModel> modelByName(const std::string& name) {
  for (const ModelInfo& m : illuminationModels())
    if (name == m.name) return m.model;
  return std::nullopt;
}

std::string modelNames() {
  std::string names;
  for (const ModelInfo& m : illuminationModels()) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

} // namespace tv
