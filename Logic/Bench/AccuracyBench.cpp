#include "Bench/AccuracyBench.h"

#include "Rendering/FramingCamera.h"
#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tv::bench {

namespace {

void applyKnob(RenderRequest& r, const std::string& name, double value) {
  for (const ModelKnob* k : knobsOf(r.model))
    if (k->name == name) return k->set(r, value);
  throw std::logic_error("accuracy bench: " + name + " is not a knob of " + modelInfo(r.model).name);
}

double rmseOf(const RenderResult& a, const RenderResult& b) {
  double sum = 0;
  for (std::size_t n = 0; n < a.color.size(); ++n) {
    const glm::vec3 d = glm::vec3(a.color[n]) - glm::vec3(b.color[n]);
    sum += double(glm::dot(d, d));
  }
  return std::sqrt(sum / (3.0 * double(a.color.size())));
}

RenderRequest scene(const ImageF& volume, const AccuracySettings& s) {
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction = TransferFunction::load("t1-skin");
  const Geometry& g = volume.geometry;
  r.camera = framingCamera(g, 30, 15);
  r.lights = {RenderLight{25, 20, glm::dvec3(1.0), 1.0}}; // placed per model by lightsFor
  r.width = s.width;
  r.height = s.height;
  return r;
}

} // namespace

std::vector<AccuracyRow> runAccuracyBench(const ImageF& volume, const AccuracySettings& s, ProgressReporter& progress) {
  std::vector<AccuracyRow> rows;
  for (const ModelDescriptor& model : illuminationModels()) {
    const std::string name = model.name;
    if (model.sweep.empty()) continue;
    if (!s.models.empty() && std::find(s.models.begin(), s.models.end(), name) == s.models.end()) continue;
    RenderRequest reference = scene(volume, s);
    reference.model = model.model;
    reference.lights = lightsFor(model.model, reference.lights, reference.camera);
    model.converge(reference);
    reference.rayCast.stepMm = s.referenceStepMm;
    reference.rayCast.earlyTerminationOpacity = 1.0;
    EffectGraph graph;
    const RenderResult converged = renderVolume(reference, graph, progress);
    for (const KnobSweep& knob : model.sweep) {
      RenderRequest base = reference;
      RenderResult baseImage;
      if (knob.stepMm > 0) {
        base.rayCast.stepMm = knob.stepMm;
        EffectGraph own;
        baseImage = renderVolume(base, own, progress);
      }
      const RenderResult& target = knob.stepMm > 0 ? baseImage : converged;
      for (double value : knob.values) {
        // Each knob moves alone from the converged settings, so its row shows its own cost.
        RenderRequest r = base;
        applyKnob(r, knob.name, value);
        EffectGraph fresh; // the first frame pays for the auxiliary structures
        RenderResult image = renderVolume(r, fresh, progress);
        const double buildMs = image.passMs["auxiliary"];
        const double megabytes = double(fresh.cachedBytes() + image.workingBytes) / (1024.0 * 1024.0);
        std::vector<double> times;
        for (int i = 0; i < s.repeats; ++i) {
          const auto start = std::chrono::steady_clock::now();
          image = renderVolume(r, fresh, progress);
          times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(times.begin(), times.end());
        const double rmse = rmseOf(image, target);
        rows.push_back({name, knob.name, value, times[times.size() / 2], buildMs, megabytes, rmse,
                        rmse > 0 ? 20.0 * std::log10(1.0 / rmse) : INFINITY});
        if (s.againstTruth) rows.back().truthRmse = s.againstTruth(r, image); // AccuracyTruth.h
      }
    }
  }
  return rows;
}

std::string accuracyCsv(const std::vector<AccuracyRow>& rows) {
  std::ostringstream out;
  out << "model,knob,value,time_ms,build_ms,memory_mb,rmse,psnr,truth_rmse\n";
  for (const auto& r : rows)
    out << r.model << "," << r.knob << "," << r.value << "," << r.timeMs << "," << r.buildMs << "," << r.memoryMb << "," << r.rmse << ","
        << r.psnr << "," << r.truthRmse << "\n";
  return out.str();
}

} // namespace tv::bench
