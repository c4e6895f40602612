#include "Bench/AccuracyBench.h"

#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tv::bench {

namespace {

struct Knob {
  std::string name; ///< a knob of Rendering/Illumination/Knobs.h
  std::vector<double> values;
  /// For knobs of the lighting, not the sampling: reference and sweep both use this step
  /// (0 = the converged reference step), so the row isolates the knob at a bearable cost.
  double stepMm = 0;
};

/// A model, its knobs, and the settings at which it is converged (the reference).
struct ModelSweep {
  IlluminationModel model;
  std::vector<Knob> knobs;
  void (*converge)(RenderRequest&);
};

const std::vector<ModelSweep>& sweeps() {
  static const Knob step{"step_mm", {2.0, 1.0, 0.5, 0.25, 0.125}};
  static const Knob termination{"early_termination", {0.8, 0.9, 0.95, 0.99, 0.999}};
  static const std::vector<ModelSweep> all = {
      {IlluminationModel::None, {step, termination}, [](RenderRequest&) {}},
      {IlluminationModel::Phong, {step, termination}, [](RenderRequest&) {}},
      {IlluminationModel::HalfAngle,
       {{"slices", {64, 128, 256, 512}}, {"light_buffer", {32, 64, 128}}},
       [](RenderRequest& r) {
         r.halfAngle.slices = 1024;
         r.halfAngle.lightBufferSize = 256;
       }},
      {IlluminationModel::DirectionalOcclusion,
       {{"slices", {64, 128, 256, 512}}, {"occlusion_samples", {1, 4, 9}}, {"buffer", {32, 64, 128}}},
       [](RenderRequest& r) {
         r.directionalOcclusion.slices = 1024;
         r.directionalOcclusion.samples = 32;
         r.directionalOcclusion.bufferSize = 256;
       }},
      {IlluminationModel::MultidirectionalOcclusion,
       {{"slices", {64, 128, 256, 512}}, {"occlusion_samples", {1, 4, 9}}, {"buffer", {32, 64, 128}}},
       [](RenderRequest& r) {
         r.multidirectionalOcclusion.slices = 1024;
         r.multidirectionalOcclusion.samples = 32;
         r.multidirectionalOcclusion.bufferSize = 256;
       }},
      {IlluminationModel::ShadowVolume,
       {step, termination, {"light_volume_scale", {0.25, 0.5, 0.75}, 0.5}, {"cone_samples", {1, 3, 5}, 0.5}},
       [](RenderRequest& r) {
         r.shadowVolume.resolutionScale = 1.0;
         r.shadowVolume.coneSamples = 9;
       }},
      {IlluminationModel::SphericalHarmonics,
       {{"bands", {1, 2, 3}, 0.5}, {"samples", {16, 32, 64}, 0.5}, {"sh_scale", {0.125, 0.1875, 0.25}, 0.5}},
       [](RenderRequest& r) {
         r.sphericalHarmonics.samples = 128;
         r.sphericalHarmonics.resolutionScale = 0.3125;
       }},
      {IlluminationModel::AmbientOcclusion,
       {{"clusters", {16, 64, 256}, 0.5}, {"bins", {4, 8, 16}, 0.5}, {"ao_scale", {0.25, 0.375, 0.5}, 0.5}},
       [](RenderRequest& r) {
         r.ambientOcclusion.clusters = 0; // one table row per grid point: no clustering error
         r.ambientOcclusion.bins = 32;
         r.ambientOcclusion.resolutionScale = 0.625;
       }},
      {IlluminationModel::ShMaterials,
       {{"bands", {1, 2, 3}, 0.5}, {"samples", {8, 16, 32}, 0.5}, {"shm_scale", {0.2, 0.25, 0.33}, 0.5}, {"chroma_bands", {1, 2, 3}, 0.5}},
       [](RenderRequest& r) {
         r.shMaterials.bleeding = true; // so chroma_bands has something to compress
         r.shMaterials.chromaBands = 4;
         r.shMaterials.samples = 64;
         r.shMaterials.resolutionScale = 0.4;
       }},
  };
  return all;
}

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
  const glm::dvec3 center = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  r.camera = Camera::orbit(center, 0.5 * glm::length(g.extent()) / std::sin(glm::radians(15.0)), 30, 15);
  RenderLight light{25, 20, glm::dvec3(1.0), 1.0};
  light.fixedInWorld = true; // in the scene, so the light volume is the scene's
  light.worldToLight = glm::dvec3(worldLights({light}, r.camera).at(0).toLight);
  r.lights = {light};
  r.width = s.width;
  r.height = s.height;
  return r;
}

} // namespace

std::vector<AccuracyRow> runAccuracyBench(const ImageF& volume, const AccuracySettings& s, ProgressReporter& progress) {
  std::vector<AccuracyRow> rows;
  for (const ModelSweep& sweep : sweeps()) {
    const std::string name = modelInfo(sweep.model).name;
    if (!s.models.empty() && std::find(s.models.begin(), s.models.end(), name) == s.models.end()) continue;
    RenderRequest reference = scene(volume, s);
    reference.model = sweep.model;
    sweep.converge(reference);
    reference.rayCast.stepMm = s.referenceStepMm;
    reference.rayCast.earlyTerminationOpacity = 1.0;
    EffectGraph graph;
    const RenderResult converged = renderVolume(reference, graph, progress);
    for (const Knob& knob : sweep.knobs) {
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
      }
    }
  }
  return rows;
}

std::string accuracyCsv(const std::vector<AccuracyRow>& rows) {
  std::ostringstream out;
  out << "model,knob,value,time_ms,build_ms,memory_mb,rmse,psnr\n";
  for (const auto& r : rows)
    out << r.model << "," << r.knob << "," << r.value << "," << r.timeMs << "," << r.buildMs << "," << r.memoryMb << "," << r.rmse << ","
        << r.psnr << "\n";
  return out.str();
}

RgbImage accuracyPlot(const std::vector<AccuracyRow>& rows, int width, int height) {
  // Written by hand: VTK's charts need an OpenGL context, and a headless bench has none.
  RgbImage plot{width, height, std::vector<std::uint8_t>(std::size_t(width * height * 3), 255)};
  auto put = [&](int x, int y, glm::ivec3 c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t n = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    plot.rgb[n] = std::uint8_t(c.r);
    plot.rgb[n + 1] = std::uint8_t(c.g);
    plot.rgb[n + 2] = std::uint8_t(c.b);
  };
  double tLo = 1e300, tHi = -1e300, eLo = 1e300, eHi = -1e300;
  for (const auto& r : rows) {
    if (!(r.rmse > 0) || !(r.timeMs > 0)) continue;
    tLo = std::min(tLo, std::log10(r.timeMs)), tHi = std::max(tHi, std::log10(r.timeMs));
    eLo = std::min(eLo, std::log10(r.rmse)), eHi = std::max(eHi, std::log10(r.rmse));
  }
  if (tLo > tHi) return plot;
  tLo = std::floor(tLo), tHi = std::ceil(tHi + 1e-9), eLo = std::floor(eLo), eHi = std::ceil(eHi + 1e-9);
  const int left = 50, right = width - 20, top = 20, bottom = height - 40;
  auto px = [&](double logT) { return int(left + (logT - tLo) / (tHi - tLo) * (right - left)); };
  auto py = [&](double logE) { return int(bottom - (logE - eLo) / (eHi - eLo) * (bottom - top)); };
  for (double d = tLo; d <= tHi + 1e-9; d += 1)
    for (int y = top; y <= bottom; ++y) put(px(d), y, {210, 210, 210}); // decades of time
  for (double d = eLo; d <= eHi + 1e-9; d += 1)
    for (int x = left; x <= right; ++x) put(x, py(d), {210, 210, 210}); // decades of error
  for (int x = left; x <= right; ++x) put(x, bottom, {0, 0, 0});
  for (int y = top; y <= bottom; ++y) put(left, y, {0, 0, 0});
  const glm::ivec3 palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};
  // Colour by model, marker by knob (filled square, hollow square, cross, plus).
  std::map<std::string, int> models;
  std::map<std::string, std::map<std::string, int>> knobs;
  std::map<std::string, glm::ivec2> previous;
  auto marker = [&](glm::ivec2 p, int shape, glm::ivec3 c) {
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        const bool edge = std::abs(dx) == 3 || std::abs(dy) == 3;
        const bool on = shape == 0 ? true : shape == 1 ? edge : shape == 2 ? std::abs(dx) == std::abs(dy) : (dx == 0 || dy == 0);
        if (on) put(p.x + dx, p.y + dy, c);
      }
  };
  for (const auto& r : rows) {
    if (!(r.rmse > 0)) continue;
    const std::string key = r.model + "/" + r.knob;
    const int colour = models.emplace(r.model, int(models.size())).first->second % 8;
    const int shape = knobs[r.model].emplace(r.knob, int(knobs[r.model].size())).first->second % 4;
    const glm::ivec2 p(px(std::log10(r.timeMs)), py(std::log10(r.rmse)));
    marker(p, shape, palette[colour]);
    if (auto it = previous.find(key); it != previous.end()) {
      const glm::ivec2 a = it->second;
      const int steps = std::max(std::abs(p.x - a.x), std::abs(p.y - a.y));
      for (int i = 0; i <= steps; ++i) put(a.x + (p.x - a.x) * i / std::max(steps, 1), a.y + (p.y - a.y) * i / std::max(steps, 1), palette[colour]);
    }
    previous[key] = p;
  }
  return plot;
}

} // namespace tv::bench
