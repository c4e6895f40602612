#pragma once
/// The ambient-occlusion model's shading policy: the local histograms' visibility under the
/// frame's TF, read along the normal, times the open hemisphere's transmittance through the
/// material above the sample (GridLookupShading's near field).
#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/Shading/GridLookupShading.h"

namespace tv {

struct AoLookup {
  struct Frame {
    const LocalHistograms* histograms;
    const std::vector<float>* table;
  };
  static Frame frame(const ShadingSetup& s) { return {s.inputs.aoHistograms, s.inputs.aoTable}; }
  static double gridScale(const RenderRequest& r) { return r.ambientOcclusion.resolutionScale; }
  static double reachMm(const RenderRequest& r) { return r.ambientOcclusion.radiusMm; }
  static bool towardLight(const Frame&, glm::vec3&) { return false; } // the sphere only
  static TV_INLINE glm::vec3 apply(const Frame& f, const glm::vec3& lookup, const NearField& near, const glm::vec3& rgb) {
    return rgb * (f.histograms->visibility(lookup, *f.table) * near.hemisphere);
  }
};

using AoShading = GridLookupShading<AoLookup>;

} // namespace tv
