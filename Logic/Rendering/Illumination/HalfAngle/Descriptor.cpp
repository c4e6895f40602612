// The `half-angle` model (Kniss et al. 2002; thesis 3.2.1): slices along the half vector.
// Its light is relative to the camera: the slicing is redone for every view anyway, and
// nothing it builds belongs to the scene.
#include "Rendering/Illumination/HalfAngle/HalfAngle.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceLighting.h"

namespace tv {

const ModelDescriptor& halfAngleModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::HalfAngle, "half-angle"};
    m.needsLight = true;
    m.slicing = true;
    m.gradients = true;
    m.knobs = {
        TV_KNOB("slices", "slices across the volume", halfAngle.slices, 8, 8192),
        TV_KNOB("light_buffer", "light-buffer texels along its longer side", halfAngle.lightBufferSize, 8, 4096),
        TV_KNOB("scattering_deg", "forward-scattering blur cone (0 = hard shadows)", halfAngle.scatteringConeDeg, 0, 80),
    };
    m.sweep = {{"slices", {64, 128, 256, 512}}, {"light_buffer", {32, 64, 128}}};
    m.converge = [](RenderRequest& r) {
      r.halfAngle.slices = 1024;
      r.halfAngle.lightBufferSize = 256;
    };
    m.slicePlan = [](const RenderRequest& r, std::string*) { return halfAnglePlan(r); };
    m.reference = [](const RenderRequest& r) { // single scattering toward the light, shaded as the slices shade
      reference::LightDefinition d;
      d.integral = reference::LightIntegral::LightRay;
      d.axis = reference::toLightOf(r);
      d.blinnPhong = true;
      d.opacityGradient = true;
      return d;
    };
    return m;
  }();
  return model;
}

} // namespace tv
