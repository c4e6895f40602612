#include "Rendering/VolumeRenderer.h"

#include "Core/Error.h"
#include "Rendering/Illumination/Auto/AutoModel.h"
#include "Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.h"
#include "Rendering/Illumination/HalfAngle/HalfAngle.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.h"
#include "Rendering/RayCaster.h"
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

/// The passes of one frame for a resolved (not Auto) model.
RenderResult renderResolved(const RenderRequest& r, EffectGraph& graph, ProgressReporter& progress) {
  RenderResult result;
  result.model = modelInfo(r.model).name;
  const ModelInfo& info = modelInfo(r.model);
  const EffectGraph::ProgressScope cancellable(graph, progress);
  RayCastInputs inputs;
  ShMaterialsFrame shMaterials; // the frame's probe and materials over the cached coefficient volumes
  {
    PassTimer timer(result, "auxiliary");
    inputs.table = &graph.table(r, result.built);
    if (info.gradients && graph.useCachedGradients(r)) inputs.gradients = &graph.gradients(r, result.built);
    if (info.normals && graph.useCachedNormals(r)) inputs.normals = &graph.normals(r, result.built);
    if (r.model == IlluminationModel::ShadowVolume) inputs.lightVolume = &graph.lightVolume(r, result.built);
    if (r.model == IlluminationModel::SphericalHarmonics) inputs.shVolume = &graph.shVolume(r, result.built);
    if (r.model == IlluminationModel::AmbientOcclusion) {
      inputs.aoHistograms = &graph.aoHistograms(r, result.built);
      inputs.aoTable = &graph.aoTable(r, result.built);
    }
    if (r.rayCast.emptySpaceSkipping) {
      inputs.bricks = &graph.bricks(r, result.built);
      inputs.brickClasses = &graph.brickClasses(r, result.built);
      if (!info.slicing) inputs.cells = &graph.cellOccupancy(r, result.built);
    }
    if (r.model == IlluminationModel::ShMaterials) { // within "auxiliary", timed on its own too
      PassTimer shTimer(result, "sh-materials");
      shMaterials = graph.shMaterials().frame(r, *inputs.table, BrickLookup(inputs.bricks, inputs.brickClasses), result.built, result.notes, progress);
      inputs.shMaterials = &shMaterials;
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
    SlicingPlan plan;
    if (r.model == IlluminationModel::HalfAngle) plan = halfAnglePlan(r);
    else if (r.model == IlluminationModel::DirectionalOcclusion) plan = directionalOcclusionPlan(r);
    else plan = multidirectionalOcclusionPlan(r, &note);
    if (!note.empty()) result.notes.push_back(note);
    renderSlices(r, inputs, plan, result, progress);
  } else {
    PassTimer timer(result, "raycast");
    castRays(r, inputs, result, progress);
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
  const bool directional = r.model == IlluminationModel::ShadowVolume || r.model == IlluminationModel::HalfAngle ||
                           r.model == IlluminationModel::MultidirectionalOcclusion || r.model == IlluminationModel::SphericalHarmonics ||
                           r.model == IlluminationModel::Auto;
  if (r.lights.empty() && directional)
    throw InputError("render", std::string(modelInfo(r.model).name) + " needs a light");
  RenderResult result;
  auto run = [&] {
    if (r.model != IlluminationModel::Auto) {
      result = renderResolved(r, graph, progress);
      return;
    }
    std::vector<std::string> built;
    const ModelChoice choice = chooseModel(r, graph.traits(r, built));
    result = renderResolved(choice.request, graph, progress);
    result.built.insert(result.built.begin(), built.begin(), built.end());
    result.notes.insert(result.notes.begin(), choice.reason);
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
