#pragma once
/// IlluminationModel::Auto: the guidelines of thesis 6.5 (and chapter 7 for masks) as a
/// decision on the request and the classified data:
///  - an opaque binary mask (two voxel values, the higher one opaque): Blinn-Phong with
///    screen-space ambient occlusion - surfaces only, as the tumor views of chapter 7 do;
///  - absolute depth asked on clearly structured data (most visible voxels opaque, as in
///    CT): half angle slicing, whose hard shadows off the view axis give a frame of reference
///    (a headlight is moved to the upper left, or it would cast no visible shadow);
///  - otherwise (relative depth or size, the default, or soft/noisy data): directional
///    occlusion - subtle, whole-dataset, headlight, no gradients or preprocessing.
#include "Rendering/RenderRequest.h"
#include "Rendering/TransferFunction.h"

#include <string>

namespace tv {

/// What the decision reads from the data: computed once per (volume, TF) by the effect graph.
struct VolumeTraits {
  int distinctValues = 0;       ///< 1, 2, or 3 meaning "three or more"
  double highestOpacity = 0;    ///< TF opacity per mm of the highest voxel value
  double opaqueFraction = 0;    ///< of the voxels with any opacity, those with >= 0.5 per mm
  template <typename T>
  static VolumeTraits of(const Image<T>& volume, const TransferFunctionTable& table);
};

struct ModelChoice {
  RenderRequest request; ///< the request with the chosen model (and its light / SSAO)
  std::string reason;
};

ModelChoice chooseModel(const RenderRequest& request, const VolumeTraits& traits);

} // namespace tv
