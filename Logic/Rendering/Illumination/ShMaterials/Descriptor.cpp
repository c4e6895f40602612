// The `sh-materials` model (thesis chapter 5): coefficient volumes Lmi on a coarse grid, the
// TF's material functions and a light probe, all in SH (eq. 5.1, shaded by eq. 5.6). Its
// structures sit in the effect graph's generic slots with the rules of 5.4.1:
//   shm-lmi             (volume, TF points, bands, chroma bands, samples, grid scale, ray length)
//   shm-materials       (the TF's materials, material samples): not the volume, not the TF points
//   shm-material-index  (builds of shm-lmi and shm-materials): only with scattering and several materials
//   shm-scattering      (builds of shm-lmi and shm-materials, radius): only with scattering
//   shm-probe           (the probe's name): read once per name
// Turning the probe or the light rebuilds nothing (they are applied per frame); a material
// change within the same TF redoes only shm-materials and what reads it. The light of the
// disk probe stays relative to the camera, as the CLI has had it for this model (Lmi never
// depends on the light, so an orbit builds nothing under either rule).
#include "Core/Error.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/ShMaterials/Scattering.h"
#include "Rendering/Illumination/ShMaterials/ShmShading.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/Reference/ShMaterialsReference.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <variant>

namespace tv {

namespace {

std::string megabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", double(bytes) / 1e6);
  return text;
}

/// What a frame hands to the ray loop: the shading inputs, the memory note and the time the
/// model's own structures took (the "sh-materials" pass, inside "auxiliary").
struct ShmPrepared {
  ShMaterialsFrame frame;
  std::string note;
  double ms = 0;
};

std::size_t coefficientBytes(const ShmCoefficients& c) { return c.bytes(); }

/// The frame's probe, turned by its rotation: the disk from the first light, or a probe file.
LightProbe probeOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const ShMaterialsSettings& s = r.shMaterials;
  const std::string name = probeName(s);
  LightProbe probe;
  if (name == "disk") {
    const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
    if (lights.empty()) throw InputError("render", "sh-materials with the disk probe needs a light");
    probe = LightProbe::disk(glm::normalize(glm::dvec3(lights.front().toLight)), glm::radians(std::clamp(s.lightRadiusDeg, 0.1, 180.0)),
                             glm::dvec3(lights.front().color), r.phong.ambient);
  } else {
    // The key is the name itself, one number per character: exact, and no camera or rotation.
    const EffectGraph::Key key{{}, 0, std::vector<double>(name.begin(), name.end())};
    probe = graph.cached<LightProbe>("shm-probe", key, built, [&] { return LightProbe::load(name); }, [](const LightProbe&) { return sizeof(LightProbe); });
  }
  if (s.probeRotationDeg != 0) probe = probe.rotated(probeRotation(s.probeRotationDeg)); // about +z (superior)
  return probe;
}

std::shared_ptr<ShmPrepared> prepareFrame(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const auto start = std::chrono::steady_clock::now();
  const ShMaterialsSettings& s = r.shMaterials;
  const Geometry& g = *volumeGeometry(r.volume);
  const int bands = std::clamp(s.bands, 1, sh::kBands);
  const TransferFunctionTable& table = graph.table(r, built);

  const ShmCoefficients& lmi = graph.cached<ShmCoefficients>(
      "shm-lmi",
      EffectGraph::keyOf(r, true, {double(bands), double(s.bleeding ? std::clamp(s.chromaBands, 1, bands) : 0), double(std::max(1, s.samples)),
                                   s.resolutionScale, s.rayLengthMm}),
      built,
      [&] {
        const BrickLookup bricks = r.rayCast.emptySpaceSkipping ? BrickLookup(&graph.bricks(r, built), &graph.brickClasses(r, built))
                                                                : BrickLookup(nullptr, nullptr);
        return std::visit([&](auto* image) { return ShmCoefficients::build(*image, table, bricks, s, graph.progress()); }, r.volume);
      },
      coefficientBytes);
  const std::vector<ProjectedMaterial>& materials = graph.cached<std::vector<ProjectedMaterial>>(
      "shm-materials", EffectGraph::Key{{}, r.transferFunction.materialsFingerprint(), {double(s.materialSamples)}}, built,
      [&] {
        std::vector<ProjectedMaterial> m = projectMaterials(r.transferFunction, std::max(1, s.materialSamples));
        if (m.size() > 255) throw InputError("materials", "at most 255 materials per transfer function");
        return m;
      },
      [](const std::vector<ProjectedMaterial>& m) { return m.size() * sizeof(ProjectedMaterial); });

  const ShmCoefficients* environment = &lmi;
  if (s.scattering && materialsScatter(materials)) {
    const std::vector<double> of{double(graph.builds("shm-lmi")), double(graph.builds("shm-materials"))};
    static const std::vector<std::uint8_t> none; // one material: every point has it, nothing to look up
    const std::vector<std::uint8_t>& index =
        materials.size() == 1 ? none
                              : graph.cached<std::vector<std::uint8_t>>(
                                    "shm-material-index", EffectGraph::Key{{}, 0, of}, built,
                                    [&] { return std::visit([&](auto* image) { return gridMaterials(*image, lmi, materials); }, r.volume); },
                                    [](const std::vector<std::uint8_t>& i) { return i.size(); });
    // |N(x)| = 10 % of the largest extent (5.4.2): a radius of 5 %.
    const glm::dvec3 extent = glm::dvec3(double(g.size[0] - 1), double(g.size[1] - 1), double(g.size[2] - 1)) * g.spacing;
    const double radius = s.scatteringRadiusMm > 0 ? s.scatteringRadiusMm : 0.05 * std::max({extent.x, extent.y, extent.z});
    std::vector<double> scatteringKey = of;
    scatteringKey.push_back(radius);
    environment = &graph.cached<ShmCoefficients>(
        "shm-scattering", EffectGraph::Key{{}, 0, scatteringKey}, built,
        [&] { return scatterCoefficients(lmi, materials, index, radius, graph.progress()); }, coefficientBytes);
  }

  const LightProbe probe = probeOf(r, graph, built);
  auto prepared = std::make_shared<ShmPrepared>();
  ShMaterialsFrame& f = prepared->frame;
  f.environment = environment;
  f.materials = &materials;
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < std::size_t(sh::kCoefficients); ++k) f.probe[c][k] = int(k) < bands * bands ? float(probe.rgb[c][k]) : 0.f;
  const glm::dvec3 power = probe.power();
  for (int c = 0; c < 3; ++c) f.inversePower[c] = power[c] > 1e-12 ? float(1.0 / power[c]) : 0.f;
  f.worldToIndex = glm::mat3(IndexSpace::of(g).worldToIndex);
  f.lookupDistanceMm = float(std::min({lmi.spacingMm.x, lmi.spacingMm.y, lmi.spacingMm.z}));
  f.bands = bands;
  prepared->note = "sh-materials: coefficient volumes " + megabytes(environment->bytes() + (environment != &lmi ? lmi.bytes() : 0));
  if (lmi.chroma > 0)
    prepared->note += "; chroma in " + std::to_string(lmi.chroma) + " of " + std::to_string(lmi.luma) + " coefficients saves " +
                      megabytes(lmi.uncompressedBytes() - lmi.bytes()) + " per volume against three full-band colour volumes";
  prepared->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return prepared;
}

} // namespace

const ModelDescriptor& shMaterialsModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::ShMaterials, "sh-materials"};
    m.gradients = true; // the lookup along the normal and the materials' axes
    m.knobs = {
        TV_KNOB("bands", "SH bands of Lmi, M and Li (1..4)", shMaterials.bands, 1, 4),
        TV_KNOB("samples", "Lmi rays per grid point", shMaterials.samples, 1, 4096),
        TV_KNOB("shm_scale", "coefficient-grid points per volume voxel", shMaterials.resolutionScale, 0.05, 1),
        TV_KNOB("ray_length_mm", "how far Lmi rays look", shMaterials.rayLengthMm, 0, 1000),
        TV_KNOB("scattering", "dipole scattering pass (0 off, 1 on)", shMaterials.scattering, 0, 1),
        TV_KNOB("bleeding", "colour bleeding: three coefficient volumes (0 off, 1 on)", shMaterials.bleeding, 0, 1),
        TV_KNOB("material_samples", "directions projecting each material function", shMaterials.materialSamples, 16, 100000),
        TV_KNOB("chroma_bands", "SH bands of the chroma volumes (1..4)", shMaterials.chromaBands, 1, 4),
        TV_KNOB("scattering_radius_mm", "scattering neighbourhood (0 = 5 % of the box)", shMaterials.scatteringRadiusMm, 0, 100),
        TV_KNOB("probe", "light probe: 0 disk light, 1 sky, 2 studio", shMaterials.probe, 0, 2),
        TV_KNOB("probe_rotation_deg", "probe turned about the superior axis", shMaterials.probeRotationDeg, -360, 360),
        TV_KNOB("light_radius_deg", "angular radius of the disk probe", shMaterials.lightRadiusDeg, 0.1, 180),
    };
    m.sweep = {{"bands", {1, 2, 3}, 0.5}, {"samples", {8, 16, 32}, 0.5}, {"shm_scale", {0.2, 0.25, 0.33}, 0.5}, {"chroma_bands", {1, 2, 3}, 0.5}};
    m.converge = [](RenderRequest& r) {
      r.shMaterials.bleeding = true; // so chroma_bands has something to compress
      r.shMaterials.chromaBands = 4;
      r.shMaterials.samples = 64;
      r.shMaterials.resolutionScale = 0.4;
    };
    m.reference = reference::shMaterialsReference; // shadows only: probe x transmittance x material over the sphere
    m.prepare = [](const RenderRequest& r, EffectGraph& graph, RayCastInputs& in, std::vector<std::string>& built) {
      std::shared_ptr<ShmPrepared> prepared = prepareFrame(r, graph, built);
      in.prepared = &prepared->frame;
      in.owned = std::move(prepared);
    };
    m.castRays = [](const RenderRequest& r, const RayCastInputs& in, RenderResult& result, ProgressReporter& progress) {
      const ShmPrepared& prepared = *static_cast<const ShmPrepared*>(in.owned.get());
      result.passMs["sh-materials"] += prepared.ms;
      result.notes.push_back(prepared.note);
      castRaysWith<ShmShading>(r, in, result, progress);
    };
    return m;
  }();
  return model;
}

} // namespace tv
