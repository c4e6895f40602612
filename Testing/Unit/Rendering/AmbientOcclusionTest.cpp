// Dynamic ambient occlusion (local histograms, k-means clusters, per-TF table) against
// geometric ground truth: an empty radius occludes nothing, a closed opaque shell everything,
// a planar surface about half; a TF change redoes only the table.
#include "Fixtures/CountingCancel.h"
#include "Fixtures/TestFixtures.h"

#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/VolumeRenderer.h"

#include "Core/Error.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

using namespace tv;

namespace {

TransferFunctionTable binaryTable() {
  TransferFunction tf;
  tf.color = {{0, glm::dvec3(1.0)}, {100, glm::dvec3(1.0)}};
  tf.opacity = {{0, 0.0}, {50, 0.0}, {100, 1.0}};
  return TransferFunctionTable::build(tf, 0, 100);
}

/// A hollow opaque sphere: radii 5..11 voxels around (20, 20, 20), empty inside and outside.
ImageF hollowShell() {
  return test::makeVolume(test::makeGeometry(41, 41, 41, {1, 1, 1}), [](std::size_t i, std::size_t j, std::size_t k) {
    const double d = std::hypot(double(i) - 20, double(j) - 20, double(k) - 20);
    return d >= 5 && d <= 11 ? 100.f : 0.f;
  });
}

RenderRequest shellScene(const ImageF& v) {
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.color = {{0, glm::dvec3(0.8)}, {100, glm::dvec3(0.8)}};
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 1.0}};
  r.camera = Camera::orbit(glm::dvec3(20), 150, 30, 20);
  r.width = r.height = 32;
  return r;
}

float centreVisibility(const ImageF& v, const AmbientOcclusionSettings& s, const glm::vec3& point) {
  const LocalHistograms h = LocalHistograms::build(v, s);
  return h.visibility(point, h.visibilityTable(binaryTable()));
}

} // namespace

TEST(AmbientOcclusion, A_point_inside_a_closed_opaque_shell_is_fully_occluded) {
  const ImageF v = hollowShell();
  AmbientOcclusionSettings s;
  s.radiusMm = 10;
  s.layers = 5; // layers of 2 mm: [6, 8] and [8, 10] lie wholly in the shell
  s.bins = 8;
  s.resolutionScale = 1.0;
  s.clusters = 0;
  EXPECT_LT(centreVisibility(v, s, glm::vec3(20, 20, 20)), 1e-6f);
  // Clustered, the centre shares its cluster with neighbours whose layers are not wholly in
  // the shell; more clusters converge to the exact answer.
  float previous = 1.f;
  for (int clusters : {16, 64, 256}) {
    s.clusters = clusters;
    const float visibility = centreVisibility(v, s, glm::vec3(20, 20, 20));
    EXPECT_LT(visibility, previous) << clusters;
    previous = visibility;
  }
  EXPECT_LT(previous, 0.01f);
  // Outside the shell, far from it, nothing occludes.
  EXPECT_GT(centreVisibility(v, s, glm::vec3(2, 2, 38)), 0.99f);
}

TEST(AmbientOcclusion, A_radius_of_zero_equals_no_occlusion) {
  const ImageF v = hollowShell();
  RenderRequest r = shellScene(v);
  r.model = IlluminationModel::None;
  EffectGraph plainGraph, aoGraph;
  const RenderResult plain = renderVolume(r, plainGraph);
  r.model = IlluminationModel::AmbientOcclusion;
  r.ambientOcclusion.radiusMm = 0;
  const RenderResult occluded = renderVolume(r, aoGraph);
  ASSERT_EQ(plain.color.size(), occluded.color.size());
  for (std::size_t n = 0; n < plain.color.size(); ++n) ASSERT_NEAR(plain.color[n].r, occluded.color[n].r, 1e-6f) << n;
  // With a radius the same scene is darker: the test could fail.
  r.ambientOcclusion.radiusMm = 6;
  const RenderResult darker = renderVolume(r, aoGraph);
  double before = 0, after = 0;
  for (std::size_t n = 0; n < plain.color.size(); ++n) before += plain.color[n].r, after += darker.color[n].r;
  EXPECT_LT(after, 0.8 * before);
}

TEST(AmbientOcclusion, A_planar_surface_is_about_half_occluded) {
  const ImageF v = test::makeVolume(test::makeGeometry(33, 33, 33, {1, 1, 1}), [](std::size_t, std::size_t, std::size_t k) {
    return k < 16 ? 100.f : 0.f;
  });
  AmbientOcclusionSettings s;
  s.radiusMm = 8;
  s.resolutionScale = 1.0;
  s.clusters = 0;
  // On the first empty layer above the surface, the lower half of the sphere is material.
  EXPECT_NEAR(centreVisibility(v, s, glm::vec3(16, 16, 16)), 0.5f, 0.1f);
}

TEST(AmbientOcclusion, A_transfer_function_change_recomputes_only_the_cluster_table) {
  const ImageF v = hollowShell();
  RenderRequest r = shellScene(v);
  r.width = r.height = 16;
  r.model = IlluminationModel::AmbientOcclusion;
  r.ambientOcclusion.clusters = 8;
  EffectGraph graph;
  renderVolume(r, graph);
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 0.3}};
  const RenderResult second = renderVolume(r, graph);
  EXPECT_EQ(graph.counters().aoHistogramBuilds, 1);
  EXPECT_EQ(graph.counters().aoTableBuilds, 2);
  EXPECT_EQ(std::count(second.built.begin(), second.built.end(), "ao-histograms"), 0);
  EXPECT_EQ(std::count(second.built.begin(), second.built.end(), "ao-table"), 1);
}

TEST(AmbientOcclusion, A_cancelled_histogram_build_stops_within_the_points_in_flight) {
  // Issue 14, defect 8: the build polled no one. It asks once per grid point (and per 256
  // training candidates, per k-means step); after the first "yes" each worker stops at its
  // next point, so the questions asked are bounded by the work items, whatever the clock.
  const ImageF v = hollowShell();
  const int workers = tbb::this_task_arena::max_concurrency();
  for (int clusters : {0, 64}) {
    SCOPED_TRACE(clusters);
    AmbientOcclusionSettings s;
    s.clusters = clusters;
    s.resolutionScale = 1.0; // 41^3 = 68,921 grid points
    for (int after : {0, 40}) {
      test::CountingCancel cancel(after);
      EXPECT_THROW(LocalHistograms::build(v, s, cancel), Cancelled);
      EXPECT_LE(cancel.asked(), after + 1 + workers) << "of 68,921 points";
    }
  }
}
