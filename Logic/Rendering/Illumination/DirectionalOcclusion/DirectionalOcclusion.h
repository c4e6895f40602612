#pragma once
/// Directional occlusion shading (Schott et al. 2009; thesis 3.3): view-aligned slices front
/// to back, the occlusion buffer blurred within a cone toward the camera (a headlight). No
/// gradients and no precomputation: each sample's colour is scaled by its visibility.
#include "Rendering/Illumination/Slicing/SliceRenderer.h"

namespace tv {

SlicingPlan directionalOcclusionPlan(const RenderRequest& request);

} // namespace tv
