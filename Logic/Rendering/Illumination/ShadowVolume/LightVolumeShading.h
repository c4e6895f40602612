#pragma once
/// The shadow-volume model's shading policy: Blinn-Phong lit by the light its light volume
/// lets through (RayCastInputs::lightVolume).
#include "Rendering/Illumination/Phong/BlinnPhongShading.h"

#include <algorithm>
#include <cmath>

namespace tv {

struct LightVolumeReaching {
  struct Frame {
    const LightVolume* volume;
    glm::vec3 offset{0.f}; ///< index-space shift toward the light
  };
  static Frame frame(const ShadingSetup& s) {
    Frame f{s.inputs.lightVolume};
    if (!s.lights.empty()) {
      // Read the light volume one light-volume voxel toward the light: a surface sample then
      // reads the light that reaches the surface, not the light already dimmed by the surface.
      const glm::dvec3 toLight = s.space.vector(glm::dvec3(s.lights.front().toLight));
      const double longest = std::max({std::abs(toLight.x), std::abs(toLight.y), std::abs(toLight.z)});
      if (longest > 0) f.offset = glm::vec3(toLight / longest / std::max(1e-3, s.request.shadowVolume.resolutionScale));
    }
    return f;
  }
  static TV_INLINE glm::vec3 at(const Frame& f, const glm::vec3& q) { return f.volume->at(q + f.offset); }
};

using LightVolumeShading = BlinnPhongShading<LightVolumeReaching>;

} // namespace tv
