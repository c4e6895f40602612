// The `phong` model: ray-cast local Blinn-Phong (thesis 3.1), the light relative to the
// camera (thesis 6.5 recommends it at the viewer).
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/Phong/BlinnPhongShading.h"

namespace tv {

const ModelDescriptor& phongModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::Phong, "phong"};
    m.normals = true;
    m.sweep = {stepSweep(), terminationSweep()};
    m.castRays = [](const RenderRequest& r, const RayCastInputs& in, RenderResult& out, ProgressReporter& p) {
      if (r.rayCast.interpolation == Interpolation::Trilinear && in.normals) castRaysWith<BlinnPhongCachedNormals>(r, in, out, p);
      else castRaysWith<BlinnPhongShading<UnitLight>>(r, in, out, p);
    };
    m.reference = [](const RenderRequest&) {
      reference::LightDefinition d; // light factor 1 on Blinn-Phong: no light transport to approximate
      d.blinnPhong = true;
      return d;
    };
    return m;
  }();
  return model;
}

} // namespace tv
