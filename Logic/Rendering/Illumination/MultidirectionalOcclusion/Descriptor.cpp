// The `multidirectional-occlusion` model (Soltészová et al. 2010; thesis 3.2.2): view-aligned
// slices and a tilted cone. Its light is relative to the camera: the technique keeps it in
// the viewer's hemisphere (at most 90 degrees from the view), which a light fixed in the
// scene would leave as the camera orbits.
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.h"

namespace tv {

const ModelDescriptor& multidirectionalOcclusionModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::MultidirectionalOcclusion, "multidirectional-occlusion"};
    m.needsLight = true;
    m.slicing = true;
    m.knobs = {
        TV_KNOB("slices", "slices across the volume", multidirectionalOcclusion.slices, 8, 8192),
        TV_KNOB("cone_angle_deg", "half opening of the occlusion cone", multidirectionalOcclusion.coneAngleDeg, 0, 80),
        TV_KNOB("occlusion_samples", "occlusion-buffer samples per texel", multidirectionalOcclusion.samples, 1, 64),
        TV_KNOB("buffer", "occlusion-buffer texels along its longer side", multidirectionalOcclusion.bufferSize, 8, 4096),
    };
    m.sweep = {{"slices", {64, 128, 256, 512}}, {"occlusion_samples", {1, 4, 9}}, {"buffer", {32, 64, 128}}};
    m.converge = [](RenderRequest& r) {
      r.multidirectionalOcclusion.slices = 1024;
      r.multidirectionalOcclusion.samples = 32;
      r.multidirectionalOcclusion.bufferSize = 256;
    };
    m.slicePlan = [](const RenderRequest& r, std::string* note) { return multidirectionalOcclusionPlan(r, note); };
    m.reference = [](const RenderRequest& r) { // cone visibility toward the light, clamped toward the viewer
      return reference::coneVisibility(multidirectionalOcclusionPlan(r, nullptr).toLight, r.multidirectionalOcclusion);
    };
    return m;
  }();
  return model;
}

} // namespace tv
