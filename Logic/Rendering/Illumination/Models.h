#pragma once
/// The illumination models by name (CLI, bench, GUI) and what each needs from the effect
/// graph.
#include "Rendering/RenderRequest.h"

#include <optional>
#include <string>
#include <vector>

namespace tv {

struct ModelInfo {
  IlluminationModel model;
  const char* name;
  bool gradients;  ///< needs opacity gradients (the slices' Blinn-Phong, or SH's and AO's lookup along the normal)
  bool normals;    ///< ray-cast Blinn-Phong: per-voxel normals shaded through a per-frame table
  bool slicing;    ///< rendered by the slice renderer instead of the ray caster
};

const std::vector<ModelInfo>& illuminationModels();
const ModelInfo& modelInfo(IlluminationModel model);
std::optional<IlluminationModel> modelByName(const std::string& name);
/// "none, phong, ..." for messages.
std::string modelNames();

} // namespace tv
