// The `directional-occlusion` model (Schott et al. 2009; thesis 3.2.2): view-aligned slices,
// the light at the camera by construction (it takes no light).
#include "Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceLighting.h"

namespace tv {

const ModelDescriptor& directionalOcclusionModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::DirectionalOcclusion, "directional-occlusion"};
    m.slicing = true;
    m.knobs = {
        TV_KNOB("slices", "slices across the volume", directionalOcclusion.slices, 8, 8192),
        TV_KNOB("cone_angle_deg", "half opening of the occlusion cone", directionalOcclusion.coneAngleDeg, 0, 80),
        TV_KNOB("occlusion_samples", "occlusion-buffer samples per texel", directionalOcclusion.samples, 1, 64),
        TV_KNOB("buffer", "occlusion-buffer texels along its longer side", directionalOcclusion.bufferSize, 8, 4096),
    };
    m.sweep = {{"slices", {64, 128, 256, 512}}, {"occlusion_samples", {1, 4, 9}}, {"buffer", {32, 64, 128}}};
    m.converge = [](RenderRequest& r) {
      r.directionalOcclusion.slices = 1024;
      r.directionalOcclusion.samples = 32;
      r.directionalOcclusion.bufferSize = 256;
    };
    m.slicePlan = [](const RenderRequest& r, std::string*) { return directionalOcclusionPlan(r); };
    m.reference = [](const RenderRequest& r) { // cone visibility toward the model's light (the camera)
      return reference::coneVisibility(directionalOcclusionPlan(r).toLight, r.directionalOcclusion);
    };
    return m;
  }();
  return model;
}

} // namespace tv
