#pragma once
/// Half angle slicing (Kniss et al. 2002; thesis 3.2): slices perpendicular to the half
/// vector between the light and the viewer - or, when the light is behind the volume (more
/// than 90 degrees from the viewer), the half vector between the light and the reversed
/// view, composited back to front. Hard shadows over the whole scene; the optional cone blur
/// of the light buffer approximates forward scattering.
#include "Rendering/Illumination/Slicing/SliceRenderer.h"

namespace tv {

SlicingPlan halfAnglePlan(const RenderRequest& request);

} // namespace tv
