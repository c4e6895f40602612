#include "Rendering/VolumeRenderer.h"

#include "Core/Error.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/Slicing/SliceRenderer.h"
#include "Rendering/RayCaster.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/ScreenSpace/ScreenSpacePasses.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>

namespace tv {

namespace {
class PassTimer {
public:
  PassTimer(RenderResult& r, const char* name) : result_(r), name_(name), start_(std::chrono::steady_clock::now()) {}
  ~PassTimer() { result_.passMs[name_] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count(); }

private:
  RenderResult& result_;
  const char* name_;
  std::chrono::steady_clock::time_point start_;
};
} // namespace

namespace {

/// The passes of one frame for a model that renders itself (no resolve).
RenderResult renderResolved(const RenderRequest& r, EffectGraph& graph, ProgressReporter& progress) {
  RenderResult result;
  const ModelDescriptor& info = modelInfo(r.model);
  result.model = info.name;
  const EffectGraph::ProgressScope cancellable(graph, progress);
  RayCastInputs inputs;
  {
    PassTimer timer(result, "auxiliary");
    inputs.table = &graph.table(r, result.built);
    if (info.gradients && graph.useCachedGradients(r)) inputs.gradients = &graph.gradients(r, result.built);
    if (info.normals && graph.useCachedNormals(r)) inputs.normals = &graph.normals(r, result.built);
    if (info.prepare) info.prepare(r, graph, inputs, result.built);
    if (r.rayCast.emptySpaceSkipping) {
      inputs.bricks = &graph.bricks(r, result.built);
      inputs.brickClasses = &graph.brickClasses(r, result.built);
      if (!info.slicing) inputs.brickReach = &graph.brickReach(r, result.built); // the ray caster's leaps
      inputs.cells = &graph.cellOccupancy(r, result.built);
    }
  }
  ShadingTable shading; // depends on the camera: every frame
  if (info.normals) {
    PassTimer timer(result, "shading-table");
    shading = ShadingTable::build(worldLights(r.lights, r.camera), glm::vec3(-r.camera.forward()), r.phong);
    inputs.shading = &shading;
  }
  if (info.slicing) {
    PassTimer timer(result, "slicing");
    std::string note;
    const SlicingPlan plan = info.slicePlan(r, &note);
    if (!note.empty()) result.notes.push_back(note);
    renderSlices(r, inputs, plan, result, progress);
  } else {
    PassTimer timer(result, "raycast");
    info.castRays(r, inputs, result, progress);
  }
  if (r.screenSpace.ssao) {
    PassTimer timer(result, "ssao");
    applySsao(result, r.screenSpace);
  }
  if (r.screenSpace.depthDarkening) {
    PassTimer timer(result, "depth-darkening");
    applyDepthDarkening(result, r.screenSpace);
  }
  if (r.screenSpace.contours) {
    PassTimer timer(result, "contours");
    applyContours(result, r.screenSpace);
  }
  return result;
}

} // namespace

RenderResult renderVolume(const RenderRequest& r, EffectGraph& graph, ProgressReporter& progress) {
  if (volumeEmpty(r.volume)) throw InputError("render", "no volume to render");
  if (r.width <= 0 || r.height <= 0 || r.width > 16384 || r.height > 16384)
    throw InputError("render", "image size " + std::to_string(r.width) + "x" + std::to_string(r.height) + " outside 1..16384");
  if (!(r.rayCast.stepMm > 1e-6) || !std::isfinite(r.rayCast.stepMm))
    throw InputError("render", "step must be a positive number of mm");
  const ModelDescriptor& model = modelInfo(r.model);
  if (r.lights.empty() && model.needsLight) throw InputError("render", std::string(model.name) + " needs a light");
  RenderResult result;
  auto run = [&] {
    if (!model.resolve) {
      result = renderResolved(r, graph, progress);
      return;
    }
    std::vector<std::string> built;
    std::string reason;
    const RenderRequest chosen = model.resolve(r, graph, built, reason);
    result = renderResolved(chosen, graph, progress);
    result.built.insert(result.built.begin(), built.begin(), built.end());
    result.notes.insert(result.notes.begin(), reason);
  };
  if (r.threads > 0) tbb::task_arena(r.threads).execute(run);
  else run();
  return result;
}

std::vector<std::uint8_t> toSrgb8(const RenderResult& image, const glm::vec3& background) {
  std::vector<std::uint8_t> out(image.color.size() * 3);
  auto encode = [](float linear) {
    linear = std::clamp(linear, 0.f, 1.f);
    const float s = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.f / 2.4f) - 0.055f;
    return std::uint8_t(std::lround(s * 255.f));
  };
  for (std::size_t n = 0; n < image.color.size(); ++n) {
    const glm::vec4 c = image.color[n];
    const glm::vec3 rgb = glm::vec3(c) + (1.f - c.a) * background;
    for (int k = 0; k < 3; ++k) out[n * 3 + std::size_t(k)] = encode(rgb[k]);
  }
  return out;
}

} // namespace tv
