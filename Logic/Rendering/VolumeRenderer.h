#pragma once
/// One frame: asks the effect graph for what the request needs, casts rays, runs the
/// requested screen-space passes, and reports time per pass and what was built.
#include "Core/Progress.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/RenderResult.h"

namespace tv {

/// Throws InputError for a request that cannot be rendered (no volume, empty image size,
/// absurd sizes, non-positive step), Cancelled when `progress` asks to stop.
RenderResult renderVolume(const RenderRequest& request, EffectGraph& graph, ProgressReporter& progress = silentProgress());

/// Composites premultiplied linear RGBA over `background` and encodes sRGB, 8 bits.
std::vector<std::uint8_t> toSrgb8(const RenderResult& image, const glm::vec3& background = glm::vec3(0.f));

} // namespace tv
