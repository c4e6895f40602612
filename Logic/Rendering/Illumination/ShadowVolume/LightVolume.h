#pragma once
/// The light volume of shadow volume propagation: the fraction of the light that reaches
/// each point, on a grid aligned with the volume (coarser by ShadowVolumeSettings::
/// resolutionScale). Built by the effect graph; depends on the volume, the TF and the light
/// direction in the scene, never on the camera.
#include "Core/Progress.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/TransferFunction.h"

#include <array>
#include <vector>

namespace tv {

struct LightVolume {
  std::array<int, 3> size{};
  glm::vec3 volumeToLight{1.f}; ///< light-volume index = volume index * this
  std::vector<glm::vec3> light; ///< per channel, in [0, 1]

  /// `toLightIndex`: direction toward the light in the volume's index space (any length).
  /// Polls `progress` before each slice (the work item; slices are serial) and throws
  /// tv::Cancelled: a cancel costs at most the slice in progress.
  template <typename T>
  static LightVolume build(const Image<T>& volume, const TransferFunctionTable& table, const glm::dvec3& toLightIndex,
                           const Geometry& geometry, const ShadowVolumeSettings& settings,
                           ProgressReporter& progress = silentProgress());
  /// Light reaching a point given in volume index coordinates (trilinear, clamped).
  glm::vec3 at(const glm::vec3& volumeIndex) const;
};

} // namespace tv
