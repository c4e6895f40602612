#pragma once
/// The registry of illumination models: one line per model in TV_ILLUMINATION_MODELS, each
/// naming the function of its folder that returns its descriptor (ModelDescriptor.h). The
/// order is the order of menus, `--model` help and the bench's rows.
#include "Rendering/Illumination/ModelDescriptor.h"

#include <optional>
#include <string>
#include <vector>

#define TV_ILLUMINATION_MODELS(X)                                                                  \
  X(noneModel)                      /* None/Descriptor.cpp */                                    \
  X(phongModel)                     /* Phong/Descriptor.cpp */                                   \
  X(halfAngleModel)                 /* HalfAngle/Descriptor.cpp */                               \
  X(directionalOcclusionModel)      /* DirectionalOcclusion/Descriptor.cpp */                    \
  X(multidirectionalOcclusionModel) /* MultidirectionalOcclusion/Descriptor.cpp */               \
  X(shadowVolumeModel)              /* ShadowVolume/Descriptor.cpp */                            \
  X(sphericalHarmonicsModel)        /* SphericalHarmonicLighting/Descriptor.cpp */               \
  X(ambientOcclusionModel)          /* AmbientOcclusion/Descriptor.cpp */                        \
  X(shMaterialsModel)               /* ShMaterials/Descriptor.cpp */                             \
  X(autoModel)                      /* Auto/Descriptor.cpp */

namespace tv {

#define TV_DECLARE_MODEL(function) const ModelDescriptor& function();
TV_ILLUMINATION_MODELS(TV_DECLARE_MODEL)
#undef TV_DECLARE_MODEL

/// Kept for the callers that knew the descriptor as the model's info.
using ModelInfo = ModelDescriptor;

const std::vector<ModelDescriptor>& illuminationModels();
/// The descriptor of a model id (each registered model has one).
const ModelDescriptor& modelInfo(IlluminationModel model);
std::optional<IlluminationModel> modelByName(const std::string& name);
/// "none, phong, ..." for messages.
std::string modelNames();

/// The lights a model renders with: for a model whose light is fixed in the world, each
/// camera-relative light is placed in the scene as `reference` sees it (so later cameras move
/// no light); other models keep their lights relative to the camera. Lights already fixed
/// stay as they are. The one light policy of the CLI, the lab, the bench and Python.
std::vector<RenderLight> lightsFor(IlluminationModel model, std::vector<RenderLight> lights, const Camera& reference);

} // namespace tv
