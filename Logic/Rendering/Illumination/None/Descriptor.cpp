// The `none` model: emission and absorption only, no light.
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/None/UnshadedShading.h"

namespace tv {

const ModelDescriptor& noneModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::None, "none"};
    m.sweep = {stepSweep(), terminationSweep()};
    m.castRays = [](const RenderRequest& r, const RayCastInputs& in, RenderResult& out, ProgressReporter& p) {
      if (r.rayCast.interpolation == Interpolation::Trilinear) castRaysWith<UnshadedShading<true>>(r, in, out, p);
      else castRaysWith<UnshadedShading<false>>(r, in, out, p);
    };
    m.reference = [](const RenderRequest&) { return reference::LightDefinition{}; }; // light factor 1
    return m;
  }();
  return model;
}

} // namespace tv
