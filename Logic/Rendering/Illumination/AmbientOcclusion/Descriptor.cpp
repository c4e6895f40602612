// The `ambient-occlusion` model (Ropinski et al. 2008; thesis 3.3.2): local histograms,
// clustered, and a per-cluster visibility table per TF. It takes no light.
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/AmbientOcclusion/AoShading.h"
#include "Rendering/Illumination/Models.h"

namespace tv {

namespace {

/// Depends on (volume, radius, layers, bins, clusters, scale); never on the TF.
const LocalHistograms& histogramsOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const AmbientOcclusionSettings& s = r.ambientOcclusion;
  const EffectGraph::Key key =
      EffectGraph::keyOf(r, false, {s.radiusMm, double(s.layers), double(s.bins), double(s.clusters), s.resolutionScale});
  return graph.cached<LocalHistograms>(
      "ao-histograms", key, built,
      [&] { return std::visit([&](auto* image) { return LocalHistograms::build(*image, s, graph.progress()); }, r.volume); },
      [](const LocalHistograms& h) { return h.bytes(); });
}

/// Per-cluster visibility: depends on the histograms and the TF; all a TF change redoes.
const std::vector<float>& tableOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  const LocalHistograms& histograms = histogramsOf(r, graph, built);
  return graph.cached<std::vector<float>>(
      "ao-table", EffectGraph::keyOf(r, true, {double(graph.builds("ao-histograms"))}), built,
      [&] { return histograms.visibilityTable(graph.table(r, built)); }, [](const std::vector<float>& t) { return t.size() * sizeof(float); });
}

} // namespace

const ModelDescriptor& ambientOcclusionModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::AmbientOcclusion, "ambient-occlusion"};
    m.gradients = true;
    m.knobs = {
        TV_KNOB("radius_mm", "neighbourhood radius (0 = no occlusion)", ambientOcclusion.radiusMm, 0, 100),
        TV_KNOB("clusters", "k-means clusters (0 = one per grid point)", ambientOcclusion.clusters, 0, 4096),
        TV_KNOB("bins", "histogram bins", ambientOcclusion.bins, 2, 256),
        TV_KNOB("layers", "concentric layers within the radius", ambientOcclusion.layers, 1, 16),
        TV_KNOB("ao_scale", "histogram-grid points per volume voxel", ambientOcclusion.resolutionScale, 0.05, 1),
    };
    m.sweep = {{"clusters", {16, 64, 256}, 0.5}, {"bins", {4, 8, 16}, 0.5}, {"ao_scale", {0.25, 0.375, 0.5}, 0.5}};
    m.converge = [](RenderRequest& r) {
      r.ambientOcclusion.clusters = 0; // one table row per grid point: no clustering error
      r.ambientOcclusion.bins = 32;
      r.ambientOcclusion.resolutionScale = 0.625;
    };
    m.prepare = [](const RenderRequest& r, EffectGraph& graph, RayCastInputs& in, std::vector<std::string>& built) {
      in.aoHistograms = &histogramsOf(r, graph, built);
      in.aoTable = &tableOf(r, graph, built);
    };
    m.castRays = &castRaysWith<AoShading>;
    m.reference = [](const RenderRequest& r) { // visibility over the sphere within the radius
      reference::LightDefinition d;
      d.integral = reference::LightIntegral::Sphere;
      d.lengthMm = r.ambientOcclusion.radiusMm;
      return d;
    };
    return m;
  }();
  return model;
}

} // namespace tv
