#pragma once
/// The spherical-harmonics model's shading policy: the SH volume's visibility, read along the
/// normal, dotted with the frame's disk light and with its uniform ambient separately; the
/// disk's part times the transmittance toward the light and the ambient's part times the open
/// hemisphere's through the material above the sample (GridLookupShading's near field).
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/Shading/GridLookupShading.h"

namespace tv {

struct ShLookup {
  struct Frame {
    const ShVolume* volume;
    std::array<float, sh::kCoefficients> disk{};    ///< (1 - ambient) x the disk light
    std::array<float, sh::kCoefficients> ambient{}; ///< ambient x the uniform light
    glm::vec3 color{1.f};
    glm::vec3 toLight{0.f}; ///< world, unit
    bool lit = false;
  };
  static Frame frame(const ShadingSetup& s) {
    Frame f{s.inputs.shVolume};
    if (!s.lights.empty()) {
      const glm::dvec3 toLight(s.lights.front().toLight);
      const double a = s.request.phong.ambient;
      const auto disk = shLightCoefficients(toLight, s.request.sphericalHarmonics, 0.0);
      const auto uniform = shLightCoefficients(toLight, s.request.sphericalHarmonics, 1.0);
      for (int i = 0; i < sh::kCoefficients; ++i) {
        f.disk[std::size_t(i)] = float(1.0 - a) * disk[std::size_t(i)];
        f.ambient[std::size_t(i)] = float(a) * uniform[std::size_t(i)];
      }
      f.color = s.lights.front().color;
      f.toLight = glm::vec3(toLight);
      f.lit = true;
    }
    return f;
  }
  static double gridScale(const RenderRequest& r) { return r.sphericalHarmonics.resolutionScale; }
  static double reachMm(const RenderRequest& r) { return r.sphericalHarmonics.rayLengthMm; }
  static bool towardLight(const Frame& f, glm::vec3& toLight) {
    toLight = f.toLight;
    return f.lit;
  }
  static TV_INLINE glm::vec3 apply(const Frame& f, const glm::vec3& lookup, const NearField& near, const glm::vec3& rgb) {
    // Both dot products in one trilinear pass over the coefficients.
    const ShVolume& v = *f.volume;
    const glm::vec2 dots = trilinearGrid(v.size, lookup * v.volumeToSh, [&](int i, int j, int k) {
      const float* c = &v.values[gridIndex(v.size, i, j, k) * std::size_t(v.coefficients)];
      glm::vec2 sum(0.f);
      for (int n = 0; n < v.coefficients; ++n) sum += c[n] * glm::vec2(f.disk[std::size_t(n)], f.ambient[std::size_t(n)]);
      return sum;
    });
    const float lit = dots.x * near.light + dots.y * near.hemisphere;
    return rgb * (f.color * std::max(0.f, lit));
  }
};

using ShShading = GridLookupShading<ShLookup>;

} // namespace tv
