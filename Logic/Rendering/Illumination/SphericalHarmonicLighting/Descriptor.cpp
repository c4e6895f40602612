// The `spherical-harmonics` model (Ritschel 2007; thesis 3.3.3): precomputed visibility in SH
// and a disk light. The light is fixed in the scene, as the CLI always had it: the lighting
// of precomputed radiance transfer belongs to the scene (an orbit shows the same lit object);
// the SH volume itself never depends on the light, so either rule builds nothing per frame.
#include "Rendering/Illumination/SphericalHarmonicLighting/Descriptor.h"

#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShShading.h"
#include "Rendering/Reference/ReferenceLighting.h"

#include <cmath>

namespace tv {

const ShVolume& shVolumeOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const SphericalHarmonicsSettings& s = r.sphericalHarmonics;
  const EffectGraph::Key key = EffectGraph::keyOf(r, true, {double(s.bands), double(s.samples), s.resolutionScale, s.rayLengthMm});
  return graph.cached<ShVolume>(
      "sh-volume", key, built,
      [&] {
        const TransferFunctionTable& t = graph.table(r, built);
        const BrickLookup lookup(&graph.bricks(r, built), &graph.brickClasses(r, built));
        const CellOccupancy& cells = graph.cellOccupancy(r, built); // the frame's empty-space skipping builds it too
        return std::visit([&](auto* image) { return ShVolume::build(*image, t, lookup, s, graph.progress(), &cells); }, r.volume);
      },
      [](const ShVolume& v) { return v.bytes(); });
}

const ModelDescriptor& sphericalHarmonicsModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::SphericalHarmonics, "spherical-harmonics"};
    m.needsLight = true;
    m.lightFixedInWorld = true;
    m.gradients = true;
    m.knobs = {
        TV_KNOB("bands", "SH bands (1..4)", sphericalHarmonics.bands, 1, 4),
        TV_KNOB("samples", "visibility rays per grid point", sphericalHarmonics.samples, 1, 4096),
        TV_KNOB("sh_scale", "SH-grid points per volume voxel", sphericalHarmonics.resolutionScale, 0.05, 1),
        TV_KNOB("ray_length_mm", "how far visibility rays look", sphericalHarmonics.rayLengthMm, 0, 1000),
        TV_KNOB("light_radius_deg", "angular radius of the disk light", sphericalHarmonics.lightRadiusDeg, 0.1, 180),
    };
    m.sweep = {{"bands", {1, 2, 3}, 0.5}, {"samples", {16, 32, 64}, 0.5}, {"sh_scale", {0.125, 0.1875, 0.25}, 0.5}};
    m.converge = [](RenderRequest& r) {
      r.sphericalHarmonics.samples = 128;
      r.sphericalHarmonics.resolutionScale = 0.3125;
    };
    m.prepare = [](const RenderRequest& r, EffectGraph& graph, RayCastInputs& in, std::vector<std::string>& built) {
      in.shVolume = &shVolumeOf(r, graph, built);
    };
    m.castRays = &castRaysWith<ShShading>;
    m.reference = [](const RenderRequest& r) { // visibility of the disk light, plus the ambient sphere
      reference::LightDefinition d;
      d.integral = reference::LightIntegral::DiskAndSphere;
      d.axis = reference::toLightOf(r);
      d.cosHalfAngle = std::cos(glm::radians(r.sphericalHarmonics.lightRadiusDeg));
      d.lengthMm = r.sphericalHarmonics.rayLengthMm;
      d.ambient = r.phong.ambient;
      return d;
    };
    return m;
  }();
  return model;
}

} // namespace tv
