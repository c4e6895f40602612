#pragma once
/// The `spherical-harmonics` model's effect-graph structure, for tests that read it.
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"

namespace tv {

/// Depends on (volume, TF, bands, samples, scale, ray length); never on the light.
const ShVolume& shVolumeOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built);

} // namespace tv
