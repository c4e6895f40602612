// The effect graph builds what a frame needs once and keeps it while its inputs stay.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

using namespace tv;

namespace {
ImageF ballVolume() {
  const Geometry g = test::makeGeometry(32, 32, 32);
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return std::hypot(double(i) - 16, double(j) - 16, double(k) - 16) < 10 ? 100.f : 0.f;
  });
}

RenderRequest ballRequest(const ImageF& ball, IlluminationModel model) {
  RenderRequest r;
  r.volume = &ball;
  r.model = model;
  r.transferFunction.color = {{0, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 0.8}};
  r.width = r.height = 24;
  if (model == IlluminationModel::HalfAngle) r.lights = {RenderLight{}};
  return r;
}

/// Eight frames around the ball: the first (of a new graph) builds what the model needs,
/// after it none may build anything. Returns the passes each frame ran.
std::vector<std::map<std::string, double>> orbit(RenderRequest& r, EffectGraph& graph) {
  std::vector<std::map<std::string, double>> passes;
  for (int frame = 0; frame < 8; ++frame) {
    r.camera = Camera::orbit(glm::dvec3(16), 120, frame * 45.0, 15);
    const RenderResult result = renderVolume(r, graph);
    if (frame == 0) EXPECT_FALSE(result.built.empty()) << "the first frame of a new graph builds its structures";
    else EXPECT_TRUE(result.built.empty()) << "frame " << frame;
    passes.push_back(result.passMs);
  }
  return passes;
}
} // namespace

TEST(EffectGraph, The_gradient_volume_is_built_once_across_an_orbit_and_again_after_the_TF_changes) {
  // Half-angle slicing shades with opacity gradients, which depend on the TF.
  const ImageF ball = ballVolume();
  RenderRequest r = ballRequest(ball, IlluminationModel::HalfAngle);
  EffectGraph graph;
  ASSERT_TRUE(graph.useCachedGradients(r));
  orbit(r, graph);
  EXPECT_EQ(graph.counters().gradientBuilds, 1);
  EXPECT_EQ(graph.counters().brickBuilds, 1);
  EXPECT_EQ(graph.counters().normalBuilds, 0); // the slices do not read normals
  r.transferFunction.opacity = {{0, 0.0}, {30, 0.0}, {100, 0.5}};
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().gradientBuilds, 2);
  EXPECT_EQ(graph.counters().brickClassBuilds, 2);
  EXPECT_EQ(graph.counters().brickBuilds, 1); // min/max depend on the voxels only
  // No shading, no gradients: an unshaded render of a new volume builds none.
  const ImageF other = ball;
  r.volume = &other;
  r.model = IlluminationModel::None;
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().gradientBuilds, 2);
}

TEST(EffectGraph, The_normal_volume_is_built_once_across_an_orbit_kept_through_a_TF_change_and_rebuilt_for_new_voxels) {
  // Ray-cast Blinn-Phong reads scalar-gradient normals: the TF is not among their inputs.
  const ImageF ball = ballVolume();
  RenderRequest r = ballRequest(ball, IlluminationModel::Phong);
  EffectGraph graph;
  ASSERT_TRUE(graph.useCachedNormals(r));
  for (const auto& passes : orbit(r, graph))
    EXPECT_EQ(passes.count("shading-table"), 1u) << "the table follows the camera, so every frame builds it";
  EXPECT_EQ(graph.counters().normalBuilds, 1);
  EXPECT_EQ(graph.counters().gradientBuilds, 0);
  r.transferFunction.opacity = {{0, 0.0}, {30, 0.0}, {100, 0.5}};
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().normalBuilds, 1);
  EXPECT_EQ(graph.counters().brickClassBuilds, 2);
  ImageF other = ball;
  other.voxels[0] = 1.f;
  r.volume = &other;
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().normalBuilds, 2);
}

#include "Bench/AccuracyBench.h"

TEST(AccuracyBench, Error_falls_as_the_step_shrinks_and_as_early_termination_tightens) {
  const Geometry g = test::makeGeometry(40, 40, 40, {1, 1, 1});
  const ImageF head = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const double r = std::hypot(double(i) - 20, double(j) - 20, double(k) - 20);
    return float(r < 16 ? 30 + 4 * r + 10 * std::sin(0.7 * double(i)) : 0);
  });
  bench::AccuracySettings s;
  s.width = s.height = 32;
  s.repeats = 1;
  const auto rows = bench::runAccuracyBench(head, s);
  for (const char* model : {"none", "phong"}) {
    std::vector<double> stepErrors, terminationErrors;
    for (const auto& r : rows) {
      if (r.model != model) continue;
      (r.knob == "step_mm" ? stepErrors : terminationErrors).push_back(r.rmse);
      EXPECT_TRUE(std::isfinite(r.timeMs) && r.timeMs > 0);
    }
    ASSERT_EQ(stepErrors.size(), 5u);
    // Steps 2 -> 0.125 mm and termination 0.8 -> 0.999: each setting at least as close.
    for (std::size_t i = 1; i < 5; ++i) EXPECT_LE(stepErrors[i], stepErrors[i - 1] * 1.05) << model << " step " << i;
    EXPECT_LT(stepErrors.back(), 0.5 * stepErrors.front()) << model;
    EXPECT_LT(terminationErrors.back(), 0.2 * terminationErrors.front()) << model;
  }
}

TEST(Rendering, A_cancelled_frame_throws_Cancelled) {
  const ImageF v(test::makeGeometry(16, 16, 16), 1.f);
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.opacity = {{0, 0.5}};
  r.camera = Camera::orbit(glm::dvec3(8), 80, 0, 0);
  EffectGraph graph;
  test::CancelAfter cancel;
  EXPECT_THROW(renderVolume(r, graph, cancel), Cancelled);
}
