#pragma once
/// The spherical-harmonics model's shading policy: the SH volume's visibility dotted with
/// the frame's light in SH, read along the normal (GridLookupShading).
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/Shading/GridLookupShading.h"

namespace tv {

struct ShLookup {
  struct Frame {
    const ShVolume* volume;
    std::array<float, sh::kCoefficients> light{};
    glm::vec3 color{1.f};
  };
  static Frame frame(const ShadingSetup& s) {
    Frame f{s.inputs.shVolume};
    if (!s.lights.empty()) {
      f.light = shLightCoefficients(glm::dvec3(s.lights.front().toLight), s.request.sphericalHarmonics, s.request.phong.ambient);
      f.color = s.lights.front().color;
    }
    return f;
  }
  static double gridScale(const RenderRequest& r) { return r.sphericalHarmonics.resolutionScale; }
  static TV_INLINE glm::vec3 apply(const Frame& f, const glm::vec3& lookup, const glm::vec3& rgb) {
    return rgb * (f.color * std::max(0.f, f.volume->dot(lookup, f.light.data())));
  }
};

using ShShading = GridLookupShading<ShLookup>;

} // namespace tv
