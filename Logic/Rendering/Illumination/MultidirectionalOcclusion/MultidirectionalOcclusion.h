#pragma once
/// Multidirectional occlusion shading (Soltészová et al. 2010; thesis 3.4): directional
/// occlusion with the light anywhere in the hemisphere facing the viewer. The cone toward
/// the light meets the previous view-aligned slice in a tilted, shifted ellipse; gathering in
/// the plane perpendicular to the light and following each texel's light ray gives exactly
/// that ellipse. A light further than `kMaxLightAngleDeg` from the viewer is clamped to it
/// (at 90 degrees the ellipse becomes infinitely long), and the plan says so.
#include "Rendering/Illumination/Slicing/SliceRenderer.h"

#include <string>

namespace tv {

constexpr double kMaxLightAngleDeg = 80.0;

/// `note` (if given) receives the clamping message, or stays empty.
SlicingPlan multidirectionalOcclusionPlan(const RenderRequest& request, std::string* note = nullptr);

} // namespace tv
