// The `shadow-volume` model (Ropinski et al. 2010; thesis 3.3.1): Blinn-Phong lit through a
// light volume propagated from the light. The light is fixed in the scene: the light volume
// is the scene's, so an orbit reuses it (thesis: it is recomputed when the light or the TF
// changes, not the view).
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/Illumination/ShadowVolume/LightVolumeShading.h"

namespace tv {

namespace {

/// Depends on (volume, TF, the first light's direction in the scene, settings).
const LightVolume& lightVolumeOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const glm::dvec3 toLight = glm::dvec3(worldLights(r.lights, r.camera).at(0).toLight);
  const ShadowVolumeSettings& s = r.shadowVolume;
  const EffectGraph::Key key = EffectGraph::keyOf(r, true,
                                                  {toLight.x, toLight.y, toLight.z, s.resolutionScale, s.coneAngleDeg, double(s.coneSamples),
                                                   s.scatteringColor.r, s.scatteringColor.g, s.scatteringColor.b});
  return graph.cached<LightVolume>(
      "light-volume", key, built,
      [&] {
        const TransferFunctionTable& t = graph.table(r, built);
        const Geometry& g = *volumeGeometry(r.volume);
        const glm::dvec3 toLightIndex = IndexSpace::of(g).vector(toLight);
        return std::visit([&](auto* image) { return LightVolume::build(*image, t, toLightIndex, g, s, graph.progress()); }, r.volume);
      },
      [](const LightVolume& v) { return v.light.size() * sizeof(glm::vec3); });
}

} // namespace

const ModelDescriptor& shadowVolumeModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::ShadowVolume, "shadow-volume"};
    m.needsLight = true;
    m.lightFixedInWorld = true;
    m.normals = true;
    m.knobs = {
        TV_KNOB("light_volume_scale", "light-volume voxels per volume voxel", shadowVolume.resolutionScale, 0.05, 1),
        TV_KNOB("cone_angle_deg", "half opening of the light cone", shadowVolume.coneAngleDeg, 0, 60),
        TV_KNOB("cone_samples", "previous-slice samples per voxel", shadowVolume.coneSamples, 1, 64),
        TV_KNOB("scattering_red", "fraction of red light scattered on", shadowVolume.scatteringColor.r, 0, 1),
        TV_KNOB("scattering_green", "fraction of green light scattered on", shadowVolume.scatteringColor.g, 0, 1),
        TV_KNOB("scattering_blue", "fraction of blue light scattered on", shadowVolume.scatteringColor.b, 0, 1),
    };
    m.sweep = {stepSweep(), terminationSweep(), {"light_volume_scale", {0.25, 0.5, 0.75}, 0.5}, {"cone_samples", {1, 3, 5}, 0.5}};
    m.converge = [](RenderRequest& r) {
      r.shadowVolume.resolutionScale = 1.0;
      r.shadowVolume.coneSamples = 9;
    };
    m.prepare = [](const RenderRequest& r, EffectGraph& graph, RayCastInputs& in, std::vector<std::string>& built) {
      in.lightVolume = &lightVolumeOf(r, graph, built);
    };
    m.castRays = &castRaysWith<LightVolumeShading>;
    m.reference = [](const RenderRequest& r) { // single scattering: attenuation toward the light, hard light
      reference::LightDefinition d;
      d.integral = reference::LightIntegral::LightRay;
      d.axis = reference::toLightOf(r);
      d.blinnPhong = true;
      return d;
    };
    return m;
  }();
  return model;
}

} // namespace tv
