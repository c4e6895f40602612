#pragma once
/// Screen-space passes on colour + depth (RenderResult), after ray casting.
///  - SSAO from depth only: for pairs of opposite samples in a disc, a pixel is occluded
///    when the mean depth of the pair is nearer than its own (a crease); planes, tilted or
///    not, stay unoccluded. Optional colour bleeding from the occluders.
///  - Depth darkening (Luft et al. 2006): dD = G_sigma * D - D; where dD < 0 (behind its
///    surroundings) colour is darkened by strength * dD / sigma_depth.
///  - Contours (thesis 7.3.1): black silhouettes at large relative depth jumps and thin
///    light-grey inner contours at small ones, thicker for nearer surfaces.
#include "Rendering/RenderRequest.h"
#include "Rendering/RenderResult.h"

#include <vector>

namespace tv {

/// Ambient-occlusion factor per pixel (1 = unoccluded); colour bleeding into `bleed`.
std::vector<float> screenSpaceAmbientOcclusion(const RenderResult& image, const ScreenSpaceSettings& s,
                                               std::vector<glm::vec3>* bleed = nullptr);
void applySsao(RenderResult& image, const ScreenSpaceSettings& s);
void applyDepthDarkening(RenderResult& image, const ScreenSpaceSettings& s);
void applyContours(RenderResult& image, const ScreenSpaceSettings& s);

} // namespace tv
