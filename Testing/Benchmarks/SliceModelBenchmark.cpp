// Issue 20's figures for the slice-based models and the shadow-volume / SH builds, each as a
// ratio to a Blinn-Phong frame measured in the same iteration (so the machine's load cancels):
// the Colin27 T1 at 384 x 384, 1 mm step, t1-skin, the accuracy bench's camera and light
// (Logic/Bench/AccuracyBench.cpp), default settings of every model, 2 threads.
//   Frame/<model>: one frame of the model (the camera orbits 7 degrees per iteration, as
//     while dragging; the slice models build nothing per frame), then one Blinn-Phong frame
//     (cached structures); counter `per_phong` = model frame / Phong frame.
//   Build/<model>: a first frame on a fresh effect graph; `build_per_phong` = its auxiliary pass
//     (everything the model builds: TF table, gradients or normals, bricks, the light or SH
//     volume; for ambient-occlusion the local histograms and their visibility table) / a cached
//     Blinn-Phong frame.
// Run (medians of 5):
//   build/Testing/Benchmarks/tv_slice_model_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "IO/NiftiIO.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeRenderer.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

using namespace tv;

namespace {

const ImageF& colin() {
  static const ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
  return t1;
}

RenderRequest scene(IlluminationModel model, double azimuth) {
  const ImageF& t1 = colin();
  const Geometry& g = t1.geometry;
  RenderRequest r;
  r.volume = &t1;
  r.transferFunction = TransferFunction::load("t1-skin");
  r.model = model;
  r.width = r.height = 384;
  r.threads = 2;
  r.rayCast.stepMm = 1.0;
  const glm::dvec3 center = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  r.camera = Camera::orbit(center, 0.5 * glm::length(g.extent()) / std::sin(glm::radians(15.0)), azimuth, 15);
  RenderLight light{25, 20, glm::dvec3(1.0), 1.0};
  light.fixedInWorld = true;
  light.worldToLight = glm::dvec3(worldLights({light}, Camera::orbit(center, 1.0, 30, 15)).at(0).toLight);
  r.lights = {light};
  return r;
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void Frame(benchmark::State& state, IlluminationModel model) {
  EffectGraph graph, phongGraph;
  renderVolume(scene(model, 30), graph);
  renderVolume(scene(IlluminationModel::Phong, 30), phongGraph);
  double modelMs = 0, phongMs = 0, azimuth = 30;
  for (auto _ : state) {
    azimuth += 7;
    auto start = std::chrono::steady_clock::now();
    const RenderResult image = renderVolume(scene(model, azimuth), graph);
    const double ms = msSince(start);
    benchmark::DoNotOptimize(image.color.data());
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderVolume(scene(IlluminationModel::Phong, azimuth), phongGraph).color.data());
    phongMs += msSince(start);
    modelMs += ms;
    state.SetIterationTime(ms / 1000.0);
  }
  state.counters["per_phong"] = modelMs / phongMs;
  state.counters["phong_ms"] = phongMs / double(state.iterations());
}

void Build(benchmark::State& state, IlluminationModel model) {
  EffectGraph phongGraph;
  renderVolume(scene(IlluminationModel::Phong, 30), phongGraph);
  double buildMs = 0, phongMs = 0;
  for (auto _ : state) {
    EffectGraph fresh;
    RenderResult image = renderVolume(scene(model, 30), fresh);
    const double ms = image.passMs["auxiliary"];
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderVolume(scene(IlluminationModel::Phong, 30), phongGraph).color.data());
    phongMs += msSince(start);
    buildMs += ms;
    state.SetIterationTime(ms / 1000.0);
  }
  state.counters["build_per_phong"] = buildMs / phongMs;
  state.counters["phong_ms"] = phongMs / double(state.iterations());
}

BENCHMARK_CAPTURE(Frame, half_angle, IlluminationModel::HalfAngle)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(Frame, directional_occlusion, IlluminationModel::DirectionalOcclusion)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(Frame, multidirectional_occlusion, IlluminationModel::MultidirectionalOcclusion)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(Build, shadow_volume, IlluminationModel::ShadowVolume)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Build, spherical_harmonics, IlluminationModel::SphericalHarmonics)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Build, ambient_occlusion, IlluminationModel::AmbientOcclusion)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

} // namespace

BENCHMARK_MAIN();
