// The `auto` model (thesis 6.5): stands for the model chosenModel picks from the request and
// the classified data (AutoModel.h); renders nothing itself.
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/Auto/AutoModel.h"
#include "Rendering/Illumination/Models.h"

namespace tv {

namespace {

/// What Auto decides on; depends on (volume, TF).
const VolumeTraits& traitsOf(const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built) {
  return graph.cached<VolumeTraits>(
      "volume-traits", EffectGraph::keyOf(r, true), built,
      [&] {
        const TransferFunctionTable& t = graph.table(r, built);
        return std::visit([&](auto* image) { return VolumeTraits::of(*image, t); }, r.volume);
      },
      [](const VolumeTraits&) { return sizeof(VolumeTraits); });
}

} // namespace

const ModelDescriptor& autoModel() {
  static const ModelDescriptor model = [] {
    ModelDescriptor m{IlluminationModel::Auto, "auto"};
    m.needsLight = true;
    m.resolve = [](const RenderRequest& r, EffectGraph& graph, std::vector<std::string>& built, std::string& reason) {
      ModelChoice choice = chooseModel(r, traitsOf(r, graph, built));
      reason = choice.reason;
      return choice.request;
    };
    return m;
  }();
  return model;
}

} // namespace tv
