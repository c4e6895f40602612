#pragma once
/// Shading by a coarse precomputed grid of visibility (spherical-harmonic lighting, ambient
/// occlusion), split at the surface into a near and a far part (issue 21):
///  - far: the grid, read one grid spacing d outside the surface along the sample's normal -
///    a grid point inside the material sees no light, and would darken the surface between
///    grid points. That point sees the occluders beyond the surface (other parts, cavities).
///  - near: what lies between the sample and that point - the semi-opaque material above the
///    sample itself, which the brute-force reference (Rendering/Reference) sees from the sample
///    and the grid cannot resolve (its spacing, 2-4 mm, is more than the 1-2 mm in which skin
///    at 0.6-0.8 opacity per mm shadows the sample). Marched at the sample over d: optical
///    depths tauN along the normal and tauL toward the light, the first step the view ray's
///    (as the reference's visibility rays: on an opaque surface the first midpoint decides),
///    then doubling (4 steps over 4 mm; doubling against a fixed step changes the face's
///    RMSE against the reference by 0.002).
/// The near factors are those of a locally flat surface of that optical depth above the
/// sample: a light direction omega is attenuated by exp(-tau / cos) - exactly exp(-tauL)
/// toward the light - and the open hemisphere, the sphere's visible part, by
///   E2(tauN) = integral_0^1 exp(-tauN / mu) dmu   (the mean over the hemisphere's cosines).
/// Reading the grid at the lookup point with these factors is what the reference gives on a
/// flat surface (exactly for the light, within ~10 % for the sphere: the lookup point also
/// sees some of the lower hemisphere); the grid alone (the old shading) was ~3x too bright in
/// the skin (E2 weighted by the compositing weights averages 1 - ln 2 = 0.31), and a plain
/// trilinear read at the sample bands with the grid (its value falls from the sky's to 0
/// within one spacing). Cost: two short marches (SH) or one (AO) per shaded sample; frames
/// about 1.6x (SH) and 1.4x (AO) the grid alone (README, "Ground truth").
/// Lookup gives the far factor and combines it with the near one:
///   struct Lookup { struct Frame; static Frame frame(const ShadingSetup&);
///                   static double gridScale(const RenderRequest&); // grid points per voxel
///                   static double reachMm(const RenderRequest&);   // the visibility rays' length
///                   static bool towardLight(const Frame&, glm::vec3& worldDirection); // false: no light ray
///                   static glm::vec3 apply(const Frame&, const glm::vec3& lookup, const NearField&, const glm::vec3& rgb); };
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Illumination/Slicing/OpticalDepthTable.h"
#include "Rendering/Shading/ShadingPolicy.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tv {

/// What the sample's own surroundings do to its light (GridLookupShading).
struct NearField {
  float hemisphere = 1.f; ///< E2(tauN): the open hemisphere's mean transmittance
  float light = 1.f;      ///< exp(-tauL): toward the light
};

/// E2(tau) = integral over mu in (0, 1] of exp(-tau / mu), tabulated on [0, 16] (beyond:
/// below 1e-8). By hand: the standard library has Ei but no E_n, and this is a 1-D table.
class HemisphereTransmittance {
public:
  static const HemisphereTransmittance& instance() {
    static const HemisphereTransmittance table;
    return table;
  }
  float operator()(float tau) const {
    const float t = std::min(float(kEntries - 1), std::max(0.f, tau) * kPerUnit);
    const int e = std::min(int(t), kEntries - 2);
    const float f = t - float(e);
    return values_[std::size_t(e)] * (1.f - f) + values_[std::size_t(e + 1)] * f;
  }

private:
  static constexpr int kEntries = 513;
  static constexpr float kPerUnit = 32.f; ///< entries per unit of optical depth
  HemisphereTransmittance() {
    for (int e = 0; e < kEntries; ++e) {
      const double tau = double(e) / kPerUnit;
      double sum = 0;
      const int n = 4000; // midpoint rule in mu; the integrand is smooth and bounded by 1
      for (int i = 0; i < n; ++i) sum += std::exp(-tau / ((i + 0.5) / n));
      values_[std::size_t(e)] = float(sum / n);
    }
  }
  std::array<float, kEntries> values_{};
};

template <typename Lookup>
struct GridLookupShading {
  static constexpr bool alwaysTrilinear = false;
  static constexpr float kNearGrowth = 2.f; ///< steps double: the first ones decide, in skin (1-2 mm)
  struct Frame {
    IndexSpace space;
    const GradientVolume* gradients; ///< null: gradients on the fly
    const TransferFunctionTable* table;
    Interpolation interpolation;
    float lookupDistance; ///< mm, one spacing of the grid
    float nearLength;     ///< mm, the near field's reach: the lookup distance, within the model's ray length
    float nearStepMm;     ///< the near field's first step: the view ray's, within [voxel / 8, voxel]
    OpticalDepthTable opticalDepth;
    bool lightRay;
    glm::vec3 lightIndex; ///< toward the light, index units per mm
    glm::vec3 boxHi;
    const HemisphereTransmittance* hemisphere;
    typename Lookup::Frame lookup;
  };
  static Frame frame(const ShadingSetup& s) {
    const Geometry& g = *volumeGeometry(s.request.volume);
    const float finest = float(std::min({g.spacing[0], g.spacing[1], g.spacing[2]}));
    const float distance = float(finest / std::clamp(Lookup::gridScale(s.request), 0.01, 1.0));
    Frame f{s.space,  s.inputs.gradients, s.inputs.table, s.request.rayCast.interpolation, distance,
            std::clamp(float(Lookup::reachMm(s.request)), 0.f, distance),
            float(std::clamp(s.request.rayCast.stepMm, finest / 8.0, double(finest))),
            OpticalDepthTable(*s.inputs.table), false, glm::vec3(0.f), glm::vec3(s.space.boxHi),
            &HemisphereTransmittance::instance(), Lookup::frame(s)};
    glm::vec3 toLight;
    if (Lookup::towardLight(f.lookup, toLight)) {
      f.lightRay = true;
      f.lightIndex = glm::vec3(s.space.vector(glm::dvec3(toLight)));
    }
    return f;
  }
  /// Optical depth from index point q along `direction` (index units per mm) over the near
  /// length, midpoints of doubling steps; stops where no light passes (tau 8: 3e-4).
  template <typename T>
  static TV_INLINE float nearDepth(const Frame& f, const VolumeSampler<T>& sampler, const glm::vec3& q, const glm::vec3& direction) {
    float tau = 0.f;
    float step = f.nearStepMm;
    for (float s = 0.f; s < f.nearLength && tau < 8.f; s += step, step *= kNearGrowth) {
      const float h = std::min(step, f.nearLength - s);
      const glm::vec3 p = q + direction * (s + 0.5f * h);
      if (p.x < 0.f || p.y < 0.f || p.z < 0.f || p.x > f.boxHi.x || p.y > f.boxHi.y || p.z > f.boxHi.z) break; // outside is empty
      tau += f.opticalDepth.perMm(sampler.trilinear(p)) * h;
    }
    return tau;
  }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame& f, const VolumeSampler<T>& sampler, const GridCell& cell, const glm::vec3& q,
                                   const glm::vec3& rgb) {
    const glm::vec3 g = f.gradients ? f.gradients->trilinearAt(cell) : opacityGradient(sampler, *f.table, q, f.interpolation);
    const glm::vec3 world = f.space.indexGradientToWorld * g;
    const float norm = glm::length(world);
    NearField nearField;
    glm::vec3 lookup = q;
    if (norm > 1e-6f) {
      const glm::vec3 outward = -glm::vec3(f.space.vector(glm::dvec3(world / norm)));
      lookup = q + f.lookupDistance * outward;
      nearField.hemisphere = (*f.hemisphere)(nearDepth(f, sampler, q, outward));
    }
    if (f.lightRay) nearField.light = std::exp(-nearDepth(f, sampler, q, f.lightIndex));
    return Lookup::apply(f.lookup, lookup, nearField, rgb);
  }
};

} // namespace tv
