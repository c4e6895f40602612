#pragma once
/// Shading by a coarse precomputed grid read along the sample's normal (spherical-harmonic
/// lighting, ambient occlusion): the grid is read one grid spacing outside the surface - a
/// grid point inside the material sees no light, and would darken the surface between grid
/// points. Lookup gives the factor at the lookup point:
///   struct Lookup { struct Frame; static Frame frame(const ShadingSetup&);
///                   static double gridScale(const RenderRequest&); // grid points per voxel
///                   static glm::vec3 apply(const Frame&, const glm::vec3& lookup, const glm::vec3& rgb); };
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Shading/ShadingPolicy.h"

#include <algorithm>

namespace tv {

template <typename Lookup>
struct GridLookupShading {
  static constexpr bool alwaysTrilinear = false;
  struct Frame {
    IndexSpace space;
    const GradientVolume* gradients; ///< null: gradients on the fly
    const TransferFunctionTable* table;
    Interpolation interpolation;
    float lookupDistance; ///< mm, one spacing of the grid
    typename Lookup::Frame lookup;
  };
  static Frame frame(const ShadingSetup& s) {
    const Geometry& g = *volumeGeometry(s.request.volume);
    const float distance =
        float(std::min({g.spacing[0], g.spacing[1], g.spacing[2]}) / std::clamp(Lookup::gridScale(s.request), 0.01, 1.0));
    return {s.space, s.inputs.gradients, s.inputs.table, s.request.rayCast.interpolation, distance, Lookup::frame(s)};
  }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame& f, const VolumeSampler<T>& sampler, const GridCell& cell, const glm::vec3& q,
                                   const glm::vec3& rgb) {
    const glm::vec3 g = f.gradients ? f.gradients->trilinearAt(cell) : opacityGradient(sampler, *f.table, q, f.interpolation);
    const glm::vec3 world = f.space.indexGradientToWorld * g;
    const float norm = glm::length(world);
    const glm::vec3 lookup = norm > 1e-6f ? q - f.lookupDistance * glm::vec3(f.space.vector(glm::dvec3(world / norm))) : q;
    return Lookup::apply(f.lookup, lookup, rgb);
  }
};

} // namespace tv
