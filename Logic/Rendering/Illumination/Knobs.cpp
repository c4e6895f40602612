#include "Rendering/Illumination/Knobs.h"

#include "Core/Error.h"
#include "Rendering/Illumination/Models.h"

#include <cmath>
#include <sstream>
#include <type_traits>

namespace tv {

#define TV_KNOB(MODEL, NAME, MEANING, FIELD, LO, HI)                                              \
  ModelKnob {                                                                                     \
    IlluminationModel::MODEL, NAME, MEANING, [](const RenderRequest& r) { return double(r.FIELD); }, \
        [](RenderRequest& r, double v) { r.FIELD = decltype(r.FIELD)(v); }, LO, HI,                 \
        std::is_integral<std::decay_t<decltype(RenderRequest{}.FIELD)>>::value                        \
  }

const std::vector<ModelKnob>& modelKnobs() {
  static const std::vector<ModelKnob> all = {
      TV_KNOB(None, "step_mm", "ray-casting step (mm)", rayCast.stepMm, 1e-3, 100),
      TV_KNOB(None, "early_termination", "opacity at which a ray stops", rayCast.earlyTerminationOpacity, 0.01, 1),
      TV_KNOB(ShadowVolume, "light_volume_scale", "light-volume voxels per volume voxel", shadowVolume.resolutionScale, 0.05, 1),
      TV_KNOB(ShadowVolume, "cone_angle_deg", "half opening of the light cone", shadowVolume.coneAngleDeg, 0, 60),
      TV_KNOB(ShadowVolume, "cone_samples", "previous-slice samples per voxel", shadowVolume.coneSamples, 1, 64),
      TV_KNOB(ShadowVolume, "scattering_red", "fraction of red light scattered on", shadowVolume.scatteringColor.r, 0, 1),
      TV_KNOB(ShadowVolume, "scattering_green", "fraction of green light scattered on", shadowVolume.scatteringColor.g, 0, 1),
      TV_KNOB(ShadowVolume, "scattering_blue", "fraction of blue light scattered on", shadowVolume.scatteringColor.b, 0, 1),
      TV_KNOB(HalfAngle, "slices", "slices across the volume", halfAngle.slices, 8, 8192),
      TV_KNOB(HalfAngle, "light_buffer", "light-buffer texels along its longer side", halfAngle.lightBufferSize, 8, 4096),
      TV_KNOB(HalfAngle, "scattering_deg", "forward-scattering blur cone (0 = hard shadows)", halfAngle.scatteringConeDeg, 0, 80),
      TV_KNOB(DirectionalOcclusion, "slices", "slices across the volume", directionalOcclusion.slices, 8, 8192),
      TV_KNOB(DirectionalOcclusion, "cone_angle_deg", "half opening of the occlusion cone", directionalOcclusion.coneAngleDeg, 0, 80),
      TV_KNOB(DirectionalOcclusion, "occlusion_samples", "occlusion-buffer samples per texel", directionalOcclusion.samples, 1, 64),
      TV_KNOB(DirectionalOcclusion, "buffer", "occlusion-buffer texels along its longer side", directionalOcclusion.bufferSize, 8, 4096),
      TV_KNOB(MultidirectionalOcclusion, "slices", "slices across the volume", multidirectionalOcclusion.slices, 8, 8192),
      TV_KNOB(MultidirectionalOcclusion, "cone_angle_deg", "half opening of the occlusion cone",
              multidirectionalOcclusion.coneAngleDeg, 0, 80),
      TV_KNOB(MultidirectionalOcclusion, "occlusion_samples", "occlusion-buffer samples per texel", multidirectionalOcclusion.samples,
              1, 64),
      TV_KNOB(MultidirectionalOcclusion, "buffer", "occlusion-buffer texels along its longer side",
              multidirectionalOcclusion.bufferSize, 8, 4096),
      TV_KNOB(SphericalHarmonics, "bands", "SH bands (1..4)", sphericalHarmonics.bands, 1, 4),
      TV_KNOB(SphericalHarmonics, "samples", "visibility rays per grid point", sphericalHarmonics.samples, 1, 4096),
      TV_KNOB(SphericalHarmonics, "sh_scale", "SH-grid points per volume voxel", sphericalHarmonics.resolutionScale, 0.05, 1),
      TV_KNOB(SphericalHarmonics, "ray_length_mm", "how far visibility rays look", sphericalHarmonics.rayLengthMm, 0, 1000),
      TV_KNOB(SphericalHarmonics, "light_radius_deg", "angular radius of the disk light", sphericalHarmonics.lightRadiusDeg, 0.1, 180),
      TV_KNOB(AmbientOcclusion, "radius_mm", "neighbourhood radius (0 = no occlusion)", ambientOcclusion.radiusMm, 0, 100),
      TV_KNOB(AmbientOcclusion, "clusters", "k-means clusters (0 = one per grid point)", ambientOcclusion.clusters, 0, 4096),
      TV_KNOB(AmbientOcclusion, "bins", "histogram bins", ambientOcclusion.bins, 2, 256),
      TV_KNOB(AmbientOcclusion, "layers", "concentric layers within the radius", ambientOcclusion.layers, 1, 16),
      TV_KNOB(AmbientOcclusion, "ao_scale", "histogram-grid points per volume voxel", ambientOcclusion.resolutionScale, 0.05, 1),
      TV_KNOB(ShMaterials, "bands", "SH bands of Lmi, M and Li (1..4)", shMaterials.bands, 1, 4),
      TV_KNOB(ShMaterials, "samples", "Lmi rays per grid point", shMaterials.samples, 1, 4096),
      TV_KNOB(ShMaterials, "shm_scale", "coefficient-grid points per volume voxel", shMaterials.resolutionScale, 0.05, 1),
      TV_KNOB(ShMaterials, "ray_length_mm", "how far Lmi rays look", shMaterials.rayLengthMm, 0, 1000),
      TV_KNOB(ShMaterials, "scattering", "dipole scattering pass (0 off, 1 on)", shMaterials.scattering, 0, 1),
      TV_KNOB(ShMaterials, "bleeding", "colour bleeding: three coefficient volumes (0 off, 1 on)", shMaterials.bleeding, 0, 1),
      TV_KNOB(ShMaterials, "material_samples", "directions projecting each material function", shMaterials.materialSamples, 16, 100000),
      TV_KNOB(ShMaterials, "chroma_bands", "SH bands of the chroma volumes (1..4)", shMaterials.chromaBands, 1, 4),
      TV_KNOB(ShMaterials, "scattering_radius_mm", "scattering neighbourhood (0 = 5 % of the box)", shMaterials.scatteringRadiusMm, 0, 100),
      TV_KNOB(ShMaterials, "probe", "light probe: 0 disk light, 1 sky, 2 studio", shMaterials.probe, 0, 2),
      TV_KNOB(ShMaterials, "probe_rotation_deg", "probe turned about the superior axis", shMaterials.probeRotationDeg, -360, 360),
      TV_KNOB(ShMaterials, "light_radius_deg", "angular radius of the disk probe", shMaterials.lightRadiusDeg, 0.1, 180),
  };
  return all;
}

#undef TV_KNOB

std::vector<const ModelKnob*> knobsOf(IlluminationModel model) {
  std::vector<const ModelKnob*> out;
  const bool rayCast = !modelInfo(model).slicing;
  for (const ModelKnob& k : modelKnobs())
    if (k.model == model || (k.model == IlluminationModel::None && rayCast)) out.push_back(&k);
  return out;
}

void applyKnobs(RenderRequest& r, const std::string& assignments) {
  std::istringstream list(assignments);
  std::string item;
  while (std::getline(list, item, ',')) {
    const std::size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const ModelKnob* knob = nullptr;
    for (const ModelKnob* k : knobsOf(r.model))
      if (name == k->name) knob = k;
    if (!knob) {
      std::string names;
      for (const ModelKnob* k : knobsOf(r.model)) names += (names.empty() ? "" : ", ") + std::string(k->name);
      throw InputError(name, std::string("not a knob of ") + modelInfo(r.model).name + " (" + names + ")");
    }
    double value = 0;
    try {
      std::size_t used = 0;
      value = eq == std::string::npos ? NAN : std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) value = NAN;
    } catch (const std::exception&) {
      value = NAN;
    }
    if (knob->integral && value != std::floor(value)) value = NAN;
    if (!(value >= knob->lo && value <= knob->hi))
      throw InputError(name, "needs a number in " + std::to_string(knob->lo) + " .. " + std::to_string(knob->hi));
    knob->set(r, value);
  }
}

} // namespace tv
