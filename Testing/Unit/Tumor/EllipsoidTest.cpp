// Minimum-volume ellipsoids of voxel components, against closed forms: the MVEE of a box
// with half-lengths h is the ellipsoid with semi-axes sqrt(3) h (John's theorem for the
// cube, mapped affinely), so a×b×c voxels give sqrt(3)/2 (a, b, c) spacing.
#include "Fixtures/TestFixtures.h"

#include "Tumor/Components.h"
#include "Tumor/MinimumVolumeEllipsoid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

using namespace tv;

namespace {

constexpr double kHalfSqrt3 = 0.8660254037844386;

std::vector<std::array<int, 3>> box(int a, int b, int c, int offset = 2) {
  std::vector<std::array<int, 3>> v;
  for (int k = 0; k < c; ++k)
    for (int j = 0; j < b; ++j)
      for (int i = 0; i < a; ++i) v.push_back({i + offset, j + offset, k + offset});
  return v;
}

std::array<double, 3> sortedRadii(const Ellipsoid& e) {
  std::array<double, 3> r{e.radii.x, e.radii.y, e.radii.z};
  std::sort(r.begin(), r.end());
  return r;
}

double worstLevel(const Ellipsoid& e, const std::vector<glm::dvec3>& points) {
  double worst = 0;
  for (const auto& p : points) worst = std::max(worst, glm::dot(p - e.center, e.shape * (p - e.center)));
  return worst;
}

MveeSettings tight() {
  MveeSettings s;
  s.tolerance = 1e-9;
  return s;
}

} // namespace

TEST(Ellipsoid, One_voxel_gives_the_sphere_around_its_cube) {
  const Geometry g = test::makeGeometry(8, 8, 8, {1.5, 1.5, 1.5}, {10, 20, 30});
  const Ellipsoid e = componentEllipsoid({{3, 4, 5}}, g, tight());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(e.radii[a], kHalfSqrt3 * 1.5, 1e-7);
  EXPECT_NEAR(glm::length(e.center - g.indexToWorld({3, 4, 5})), 0.0, 1e-9);
}

TEST(Ellipsoid, A_box_of_voxels_gives_semi_axes_sqrt3_over_2_times_its_sides_also_rotated_in_the_image) {
  for (double degrees : {0.0, 37.0}) {
    const Geometry g = test::makeGeometry(20, 20, 20, {0.8, 1.2, 2.0}, {-5, 3, 7}, test::rotation(degrees, {1, -2, 0.5}));
    const Ellipsoid e = componentEllipsoid(box(5, 3, 2), g, tight());
    std::array<double, 3> expected{kHalfSqrt3 * 5 * 0.8, kHalfSqrt3 * 3 * 1.2, kHalfSqrt3 * 2 * 2.0};
    std::sort(expected.begin(), expected.end());
    const auto radii = sortedRadii(e);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(radii[std::size_t(a)], expected[std::size_t(a)], 1e-6 * expected[2]) << degrees;
    // The box centre is the ellipsoid centre.
    EXPECT_NEAR(glm::length(e.center - g.indexToWorld({4, 3, 2.5})), 0.0, 1e-6);
  }
}

TEST(Ellipsoid, Every_voxel_corner_lies_inside) {
  std::mt19937 random(3);
  const Geometry g = test::makeGeometry(30, 30, 30, {1, 1, 2});
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::array<int, 3>> voxels;
    for (int v = 0; v < 40; ++v) voxels.push_back({int(random() % 8), int(random() % 6), int(random() % 5)});
    MveeSettings s;
    s.tolerance = 1e-3; // even a loose run must contain everything after its final scaling
    const Ellipsoid e = componentEllipsoid(voxels, g, s);
    EXPECT_LE(worstLevel(e, voxelCorners(voxels, g)), 1.0 + 1e-9) << trial;
  }
}

TEST(Ellipsoid, Hull_reduction_agrees_with_all_corners_on_random_small_components) {
  std::mt19937 random(11);
  const Geometry g = test::makeGeometry(30, 30, 30, {0.9, 1.1, 1.3});
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<std::array<int, 3>> voxels;
    const int count = 2 + int(random() % 30);
    for (int v = 0; v < count; ++v) voxels.push_back({int(random() % 6), int(random() % 6), int(random() % 6)});
    MveeSettings hull = tight(), all = tight();
    all.hullReduction = false;
    const Ellipsoid a = componentEllipsoid(voxels, g, hull), b = componentEllipsoid(voxels, g, all);
    ASSERT_TRUE(a.converged && b.converged);
    EXPECT_LT(a.points, b.points);
    EXPECT_NEAR(a.volumeMm3 / b.volumeMm3, 1.0, 1e-3) << trial;
  }
}

TEST(Ellipsoid, One_voxel_thin_planes_and_lines_stay_finite_and_exact) {
  const Geometry g = test::makeGeometry(40, 40, 40);
  const Ellipsoid plane = componentEllipsoid(box(12, 9, 1), g, tight());
  const auto pr = sortedRadii(plane);
  EXPECT_NEAR(pr[0], kHalfSqrt3 * 1, 1e-6);
  EXPECT_NEAR(pr[1], kHalfSqrt3 * 9, 1e-5);
  EXPECT_NEAR(pr[2], kHalfSqrt3 * 12, 1e-5);
  const Ellipsoid line = componentEllipsoid(box(1, 1, 30), g, tight());
  const auto lr = sortedRadii(line);
  EXPECT_TRUE(std::isfinite(line.volumeMm3));
  EXPECT_NEAR(lr[0], kHalfSqrt3, 1e-6);
  EXPECT_NEAR(lr[2], kHalfSqrt3 * 30, 1e-4);
  // A diagonal line of voxels: still a proper 3-D point set.
  std::vector<std::array<int, 3>> diagonal;
  for (int t = 0; t < 10; ++t) diagonal.push_back({t, t, t});
  const Ellipsoid d = componentEllipsoid(diagonal, g, tight());
  EXPECT_TRUE(std::isfinite(d.volumeMm3));
  EXPECT_GT(sortedRadii(d)[0], 0.5);
}

TEST(Ellipsoid, Tighter_tolerances_cost_iterations_and_buy_accuracy) {
  // What accuracy costs: volume error against a 1e-10 run, iterations and time per tolerance.
  std::vector<std::array<int, 3>> voxels;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 15; ++i)
        if (std::pow((i - 7) / 7.5, 2) + std::pow((j - 5.5) / 6.0, 2) + std::pow((k - 4) / 4.5, 2) < 1.0 + 0.3 * std::sin(i + j))
          voxels.push_back({i, j, k});
  const Geometry g = test::makeGeometry(20, 20, 20, {1, 1, 1.5});
  MveeSettings reference;
  reference.tolerance = 1e-10;
  const double exact = componentEllipsoid(voxels, g, reference).volumeMm3;
  int previousIterations = -1;
  std::printf("%10s %10s %10s %14s %12s\n", "tolerance", "away", "iterations", "volume error", "time ms");
  for (bool away : {false, true})
    for (double tol : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6}) {
      if (!away && tol < 1e-4) continue; // plain Khachiyan needs more than 200000 iterations here
      MveeSettings s;
      s.tolerance = tol;
      s.awaySteps = away;
      const auto start = std::chrono::steady_clock::now();
      const Ellipsoid e = componentEllipsoid(voxels, g, s);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const double error = e.volumeMm3 / exact - 1.0;
      std::printf("%10.0e %10s %10d %14.3e %12.3f\n", tol, away ? "yes" : "no", e.iterations, error, ms);
      // After the final scaling every result encloses the points, so it can only be larger
      // than the optimum, by at most (1 + 4/3 tol)^(3/2) (the gap in the lifted space).
      EXPECT_TRUE(e.converged) << tol;
      EXPECT_GE(error, -1e-9);
      EXPECT_LE(error, std::pow(1.0 + 4.0 / 3.0 * tol, 1.5) - 1.0 + 1e-9);
      if (tol == 1e-1) previousIterations = -1;
      EXPECT_GE(e.iterations, previousIterations);
      previousIterations = e.iterations;
    }
}

TEST(Components, Components_are_26_connected_and_sorted_by_size) {
  ImageU8 mask(test::makeGeometry(10, 10, 10), 0);
  mask.at(1, 1, 1) = mask.at(2, 2, 2) = 1;              // corner-touching: one component
  mask.at(7, 7, 7) = mask.at(7, 7, 8) = mask.at(7, 8, 8) = 1; // a second, larger one
  mask.at(4, 8, 1) = 1;                                   // a third
  const auto components = connectedComponents(mask);
  ASSERT_EQ(components.size(), 3u);
  EXPECT_EQ(components[0].voxels.size(), 3u);
  EXPECT_EQ(components[1].voxels.size(), 2u);
  EXPECT_EQ(components[2].voxels.size(), 1u);
  EXPECT_TRUE(connectedComponents(ImageU8(test::makeGeometry(3, 3, 3), 0)).empty());
}

TEST(Components, Voxel_indices_are_those_of_the_whole_grid_wherever_the_component_lies) {
  // Labelling runs on the bounding box of the set voxels: the indices must come back in the
  // whole grid's frame, at the far corner as well as in the middle.
  ImageU8 mask(test::makeGeometry(20, 15, 12), 0);
  mask.at(19, 14, 11) = mask.at(18, 14, 11) = 1;
  mask.at(9, 6, 5) = 1;
  const auto components = connectedComponents(mask);
  ASSERT_EQ(components.size(), 2u);
  std::vector<std::array<int, 3>> large = components[0].voxels;
  std::sort(large.begin(), large.end());
  EXPECT_EQ(large, (std::vector<std::array<int, 3>>{{18, 14, 11}, {19, 14, 11}}));
  EXPECT_EQ(components[1].voxels, (std::vector<std::array<int, 3>>{{9, 6, 5}}));
}

TEST(Ellipsoid, Points_qhull_cannot_hull_are_an_input_error_saying_so) {
  // Issue 14, defect 10: the message names qhull's status; the CLI adds the file, the region
  // and the component (CommandEllipsoids). Coplanar points have no 3-D hull (qhull status 2,
  // qh_ERRsingular, or 4 qh_ERRqhull by version): never a crash or an abort.
  std::vector<glm::dvec3> flat;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) flat.push_back({double(i), double(j), 3.0});
  const std::string message = test::inputErrorOf([&] { convexHullVertices(flat); });
  EXPECT_EQ(message.rfind("convex hull: qhull failed (status ", 0), 0u) << message;
}
