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

TEST(AmbientOcclusion, Histograms_from_row_prefix_runs_equal_a_count_over_every_neighbour) {
  // Issue 20: the histograms come from differences of per-row prefix histograms over runs of
  // the neighbourhood, on rows padded past the grid. Second method: for each point, every
  // offset within the radius counted one by one, its value split between the two nearest
  // nodes; outside the grid counts as empty. The stored bytes' cumulative sums must match the
  // counted ones within the byte rounding (1/510) - at the borders, in uniform regions (the
  // shortcut) and with anisotropic spacing (different reach per axis).
  const ImageF v = test::makeVolume(test::makeGeometry(23, 19, 17, {1.0, 1.25, 1.5}), [](std::size_t i, std::size_t j, std::size_t k) {
    if (k < 4) return 30.f;                                                   // a uniform slab
    return float((i * 7 + j * 13 + k * 29) % 41) + (i > 11 ? 40.f : 0.f);      // structure
  });
  for (int bins : {16, 5, 40}) { // the 16-count kernel, an 8-count one, the kernel of any width
    SCOPED_TRACE(bins);
    AmbientOcclusionSettings s;
    s.radiusMm = 4.5;
    s.layers = 3;
    s.bins = bins;
    s.clusters = 0;
    s.resolutionScale = 1.0; // grid = voxels: each point's value is its voxel's
    const LocalHistograms h = LocalHistograms::build(v, s);
    ASSERT_EQ(h.size, (std::array<int, 3>{23, 19, 17}));
    const double lo = h.binValue.front(), hi = h.binValue.back();
    const glm::dvec3 spacing(1.0, 1.25, 1.5);
    std::vector<glm::ivec4> offsets; // di, dj, dk, layer
    std::vector<double> perLayer(3, 0.0);
    for (int k = -3; k <= 3; ++k)
      for (int j = -4; j <= 4; ++j)
        for (int i = -5; i <= 5; ++i) {
          const double d = glm::length(glm::dvec3(i, j, k) * spacing);
          if (d == 0.0 || d > s.radiusMm) continue;
          const int layer = std::min(2, int(d / (s.radiusMm / 3)));
          offsets.push_back({i, j, k, layer});
          perLayer[std::size_t(layer)] += 1;
        }
    double worst = 0;
    for (int k = 0; k < 17; ++k)
      for (int j = 0; j < 19; ++j)
        for (int i = 0; i < 23; ++i) {
          std::vector<double> expected(std::size_t(3 * bins), 0.0);
          for (const glm::ivec4& o : offsets) {
            const int a = i + o.x, b = j + o.y, c = k + o.z;
            if (a < 0 || b < 0 || c < 0 || a >= 23 || b >= 19 || c >= 17) continue;
            const double x = std::clamp((double(v.voxels[std::size_t(a + 23 * (b + 19 * c))]) - lo) / (hi - lo) * (bins - 1), 0.0, double(bins - 1));
            const int node = std::min(int(x), bins - 2);
            expected[std::size_t(o.w * bins + node)] += (1 - (x - node)) / perLayer[std::size_t(o.w)];
            expected[std::size_t(o.w * bins + node + 1)] += (x - node) / perLayer[std::size_t(o.w)];
          }
          const std::uint8_t* stored = &h.histograms[std::size_t(i + 23 * (j + 19 * k)) * std::size_t(3 * bins)];
          for (int l = 0; l < 3; ++l) {
            double want = 0, got = 0;
            for (int b = 0; b < bins; ++b) {
              want += expected[std::size_t(l * bins + b)];
              got += stored[l * bins + b] / 255.0;
              worst = std::max(worst, std::abs(want - got));
            }
          }
        }
    EXPECT_LE(worst, 1.0 / 510 + 1e-4);
  }
}
