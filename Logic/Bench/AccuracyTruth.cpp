#include "Bench/AccuracyTruth.h"

#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/AnalyticScenes.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/Reference/ReferenceRenderer.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace tv::bench {

struct TruthReferences::Cached {
  RenderResult image;
  TruthReferenceInfo info;
};

namespace {

/// What the reference of a request depends on besides the scene (volume, TF, camera, size,
/// which a bench run keeps per scene): the settings that define the light the model
/// approximates - not the model's name, so models of one definition share a reference.
std::string referenceKey(const RenderRequest& r) {
  std::ostringstream key;
  key.precision(10);
  key << "vol " << volumeVoxels(r.volume) << " v" << r.volumeVersion << " tf " << r.transferFunction.fingerprint()
      << " " << r.width << "x" << r.height << " eye " << r.camera.eye.x << "," << r.camera.eye.y << "," << r.camera.eye.z;
  for (const RenderLight& l : r.lights) key << " light " << l.azimuthDeg << "," << l.elevationDeg << "," << l.fixedInWorld << "," << l.worldToLight.x << "," << l.worldToLight.y << "," << l.worldToLight.z;
  // The model's light definition is what its reference integrates: the same definition, the
  // same reference (the descriptor says it; no model ids here).
  const reference::LightDefinition d = reference::lightDefinition(r);
  key << " integral " << int(d.integral) << " axis " << d.axis.x << "," << d.axis.y << "," << d.axis.z << " cos " << d.cosHalfAngle
      << " length " << d.lengthMm << " ambient " << d.ambient << " gradient " << d.opacityGradient;
  if (!d.key.empty()) key << " " << d.key;
  if (d.blinnPhong) key << " phong " << r.phong.ambient << "," << r.phong.diffuse << "," << r.phong.specular << "," << r.phong.shininess;
  return key.str();
}

} // namespace

TruthReferences::TruthReferences(const TruthSettings& settings, ProgressReporter& progress) : settings_(settings), progress_(progress) {}
TruthReferences::~TruthReferences() = default;

double TruthReferences::rmseAgainstTruth(const RenderRequest& request, const RenderResult& image) {
  if (!modelInfo(request.model).reference) return std::numeric_limits<double>::quiet_NaN(); // no reference: no truth column
  const std::string key = referenceKey(request);
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    const auto start = std::chrono::steady_clock::now();
    reference::ConvergenceEstimate estimate = reference::convergedReference(request, settings_.reference, progress_);
    auto cached = std::make_unique<Cached>();
    cached->image = std::move(estimate.image);
    cached->info = {modelInfo(request.model).name, key, estimate.noiseRmse, estimate.directions,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
    it = cache_.emplace(key, std::move(cached)).first;
  }
  return reference::rmse(image, it->second->image);
}

std::vector<TruthReferenceInfo> TruthReferences::references() const {
  std::vector<TruthReferenceInfo> out;
  for (const auto& [key, cached] : cache_) out.push_back(cached->info);
  return out;
}

std::function<double(const RenderRequest&, const RenderResult&)> TruthReferences::hook() {
  return [this](const RenderRequest& r, const RenderResult& image) { return rmseAgainstTruth(r, image); };
}

std::vector<TruthSceneRow> runTruthScenes(const AccuracySettings& settings, TruthReferences& references, ProgressReporter& progress) {
  std::vector<TruthSceneRow> rows;
  for (const reference::AnalyticScene& scene : reference::analyticScenes()) {
    for (const ModelInfo& info : illuminationModels()) {
      const IlluminationModel model = info.model;
      const std::string name = modelInfo(model).name;
      if (!info.reference) continue; // auto stands for another model; a model may have no reference yet
      if (!settings.models.empty() && std::find(settings.models.begin(), settings.models.end(), name) == settings.models.end()) continue;
      RenderRequest r = scene.request();
      r.model = model;
      EffectGraph graph;
      const RenderResult image = renderVolume(r, graph, progress);
      const double error = references.rmseAgainstTruth(r, image);
      double noise = 0;
      for (const TruthReferenceInfo& info : references.references())
        if (info.key == referenceKey(r)) noise = info.noiseRmse;
      rows.push_back({scene.name, name, error, noise});
    }
  }
  return rows;
}

} // namespace tv::bench
