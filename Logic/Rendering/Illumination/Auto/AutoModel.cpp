#include "Rendering/Illumination/Auto/AutoModel.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tv {

template <typename T>
VolumeTraits VolumeTraits::of(const Image<T>& volume, const TransferFunctionTable& table) {
  VolumeTraits t;
  T values[3]{};
  std::size_t visible = 0, opaque = 0;
  for (const T& v : volume.voxels) {
    if (t.distinctValues < 3 && std::find(values, values + t.distinctValues, v) == values + t.distinctValues) values[t.distinctValues++] = v;
    const float a = table.lookup(float(v)).a;
    visible += a > 0.f;
    opaque += a >= 0.5f;
  }
  if (!volume.voxels.empty())
    t.highestOpacity = table.lookup(float(*std::max_element(volume.voxels.begin(), volume.voxels.end()))).a;
  t.opaqueFraction = visible ? double(opaque) / double(visible) : 0.0;
  return t;
}

ModelChoice chooseModel(const RenderRequest& r, const VolumeTraits& traits) {
  ModelChoice c{r, ""};
  std::ostringstream why;
  why.precision(2);
  if (traits.distinctValues <= 2 && traits.highestOpacity >= 0.9) {
    c.request.model = IlluminationModel::Phong;
    c.request.screenSpace.ssao = true;
    why << "auto: phong + SSAO - an opaque binary mask shows only surfaces; screen-space ambient occlusion shades them "
           "(thesis ch. 7)";
  } else if (r.task == ViewingTask::AbsoluteDepth && traits.opaqueFraction >= 0.5) {
    c.request.model = IlluminationModel::HalfAngle;
    why << "auto: half-angle - absolute depth on clearly structured data (" << 100 * traits.opaqueFraction
        << " % of visible voxels opaque): hard shadows off the view axis give a frame of reference (thesis 6.5)";
    const bool headlight = !r.lights.empty() && !r.lights[0].fixedInWorld && r.lights[0].azimuthDeg == 0 && r.lights[0].elevationDeg == 0;
    if (headlight) {
      c.request.lights[0].azimuthDeg = -35;
      c.request.lights[0].elevationDeg = 35;
      why << "; the headlight moved to the upper left, or its shadows would hide behind the objects";
    }
  } else {
    c.request.model = IlluminationModel::DirectionalOcclusion;
    if (r.task == ViewingTask::AbsoluteDepth)
      why << "auto: directional-occlusion - absolute depth asked, but only " << 100 * traits.opaqueFraction
          << " % of visible voxels are opaque (soft or noisy data), where cast shadows confuse more than help (thesis 6.5)";
    else
      why << "auto: directional-occlusion - subtle, whole-dataset occlusion from a headlight: the best relative depth and size "
             "perception in the study, for all modalities (thesis 6.5)";
  }
  c.reason = why.str();
  return c;
}

template VolumeTraits VolumeTraits::of<float>(const Image<float>&, const TransferFunctionTable&);
template VolumeTraits VolumeTraits::of<std::uint8_t>(const Image<std::uint8_t>&, const TransferFunctionTable&);
template VolumeTraits VolumeTraits::of<std::uint16_t>(const Image<std::uint16_t>&, const TransferFunctionTable&);
template VolumeTraits VolumeTraits::of<std::int16_t>(const Image<std::int16_t>&, const TransferFunctionTable&);

} // namespace tv
