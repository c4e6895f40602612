// Curve skeleton and surface change on shapes with known answers.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Tumor/Components.h"
#include "Tumor/CurveSkeleton.h"
#include "Tumor/SurfaceChange.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

using namespace tv;

namespace {

ImageU8 shape(int nx, int ny, int nz, const std::function<bool(double, double, double)>& inside) {
  ImageU8 m(test::makeGeometry(std::size_t(nx), std::size_t(ny), std::size_t(nz)), 0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.at(std::size_t(i), std::size_t(j), std::size_t(k)) = inside(i, j, k);
  return m;
}

std::vector<glm::dvec3> points(const ImageU8& m) {
  std::vector<glm::dvec3> out;
  const auto& s = m.geometry.size;
  for (std::size_t k = 0; k < s[2]; ++k)
    for (std::size_t j = 0; j < s[1]; ++j)
      for (std::size_t i = 0; i < s[0]; ++i)
        if (m.at(i, j, k)) out.push_back(glm::dvec3(i, j, k));
  return out;
}

std::size_t count(const ImageU8& m) {
  std::size_t n = 0;
  for (auto v : m.voxels) n += v != 0;
  return n;
}

/// Number of 6-connected background components (1 + cavities) and a loop check through the
/// Euler characteristic of the voxel complex: V - E + F - C.
long eulerCharacteristic(const ImageU8& m) {
  std::set<std::array<int, 3>> vertices, edges, faces;
  long cubes = 0;
  for (const auto& p : points(m)) {
    ++cubes;
    const int x = int(p.x) * 2, y = int(p.y) * 2, z = int(p.z) * 2; // doubled: elements at odd/even coordinates
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int odd = (dx != 0) + (dy != 0) + (dz != 0);
          const std::array<int, 3> c{x + dx, y + dy, z + dz};
          if (odd == 3) vertices.insert(c);
          else if (odd == 2) edges.insert(c);
          else if (odd == 1) faces.insert(c);
        }
  }
  return long(vertices.size()) - long(edges.size()) + long(faces.size()) - cubes;
}

} // namespace

TEST(SimplePoint, Classic_configurations_are_classified) {
  auto bit = [](int x, int y, int z) { return 1u << ((x + 1) + 3 * (y + 1) + 9 * (z + 1)); };
  const std::uint32_t centre = bit(0, 0, 0);
  EXPECT_FALSE(isSimplePoint(centre));                                        // isolated point
  EXPECT_TRUE(isSimplePoint(centre | bit(1, 0, 0)));                           // end of a line
  EXPECT_FALSE(isSimplePoint(centre | bit(1, 0, 0) | bit(-1, 0, 0)));          // inside a line
  EXPECT_FALSE(isSimplePoint((1u << 27) - 1u));                                 // interior
  std::uint32_t half = 0;                                                       // a flat side
  for (int n = 0; n < 27; ++n)
    if (n / 9 <= 1) half |= 1u << n;
  EXPECT_TRUE(isSimplePoint(half));
}

TEST(CurveSkeleton, A_cylinder_thins_to_a_straight_line_on_its_axis) {
  const ImageU8 cylinder = shape(21, 21, 40, [](double i, double j, double k) {
    return std::hypot(i - 10, j - 10) <= 6 && k >= 3 && k <= 36;
  });
  const ImageU8 s = curveSkeleton(cylinder);
  const auto p = points(s);
  ASSERT_FALSE(p.empty());
  double zmin = 1e9, zmax = -1e9;
  for (const auto& q : p) {
    EXPECT_LE(std::hypot(q.x - 10, q.y - 10), 1.0) << q.x << "," << q.y << "," << q.z;
    zmin = std::min(zmin, q.z), zmax = std::max(zmax, q.z);
  }
  EXPECT_GE(zmax - zmin, 20.0); // most of the 34-voxel length survives
  EXPECT_EQ(connectedComponents(s).size(), 1u);
}

TEST(CurveSkeleton, A_torus_keeps_one_loop_on_its_centre_circle) {
  const ImageU8 torus = shape(40, 40, 16, [](double i, double j, double k) {
    const double r = std::hypot(i - 19.5, j - 19.5);
    return std::hypot(r - 12, k - 7.5) <= 4;
  });
  const ImageU8 s = curveSkeleton(torus);
  EXPECT_EQ(eulerCharacteristic(torus), 0); // a solid torus
  EXPECT_EQ(eulerCharacteristic(s), 0);     // still one loop
  EXPECT_EQ(connectedComponents(s).size(), 1u);
  for (const auto& q : points(s)) {
    EXPECT_NEAR(std::hypot(q.x - 19.5, q.y - 19.5), 12.0, 1.6);
    EXPECT_NEAR(q.z, 7.5, 1.6);
  }
  EXPECT_LT(count(s), 150u); // a curve, not a surface
}

TEST(CurveSkeleton, Bars_of_every_width_from_2_to_8_keep_a_skeleton_along_their_length) {
  for (int w = 2; w <= 8; ++w) {
    const ImageU8 bar = shape(w + 4, w + 4, 40, [w](double i, double j, double k) {
      return i >= 2 && i < 2 + w && j >= 2 && j < 2 + w && k >= 2 && k < 38;
    });
    const auto p = points(curveSkeleton(bar));
    ASSERT_FALSE(p.empty()) << w;
    double zmin = 1e9, zmax = -1e9;
    for (const auto& q : p) zmin = std::min(zmin, q.z), zmax = std::max(zmax, q.z);
    EXPECT_GE(zmax - zmin, 36 - w - 2) << "width " << w;
  }
}

TEST(CurveSkeleton, The_skeleton_lies_inside_and_keeps_one_component_per_component) {
  const ImageU8 two = shape(30, 20, 20, [](double i, double j, double k) {
    return std::hypot(i - 7, j - 10, k - 10) <= 5 || (i >= 16 && i <= 27 && j >= 6 && j <= 12 && k >= 8 && k <= 11);
  });
  const ImageU8 s = curveSkeleton(two);
  for (std::size_t n = 0; n < s.voxels.size(); ++n) EXPECT_TRUE(!s.voxels[n] || two.voxels[n]) << n;
  EXPECT_EQ(connectedComponents(s).size(), 2u);
  const ImageU8 single = shape(5, 5, 5, [](double i, double j, double k) { return i == 2 && j == 2 && k == 2; });
  EXPECT_EQ(count(curveSkeleton(single)), 1u);
}

TEST(SurfaceChange, Concentric_balls_of_radius_10_and_14_give_growth_only_with_median_4_mm) {
  auto ball = [](double r) {
    return shape(40, 40, 40, [r](double i, double j, double k) { return std::hypot(i - 20, j - 20, k - 20) <= r; });
  };
  const SurfaceChange c = computeSurfaceChange(ball(10), ball(14));
  EXPECT_EQ(c.shrinkVoxels, 0u);
  EXPECT_GT(c.growthVoxels, 1000u);
  EXPECT_NEAR(c.medianMm, 4.0, 1.0);
}

TEST(SurfaceChange, A_shifted_ball_grows_on_one_side_and_shrinks_on_the_other) {
  auto ball = [](double cx) {
    return shape(40, 30, 30, [cx](double i, double j, double k) { return std::hypot(i - cx, j - 15, k - 15) <= 8; });
  };
  const SurfaceChange c = computeSurfaceChange(ball(18), ball(21));
  ASSERT_GT(c.growthVoxels, 0u);
  ASSERT_GT(c.shrinkVoxels, 0u);
  for (const auto& v : c.vectors) {
    if (v.growth) {
      EXPECT_GT(v.position.x, 18.0);
    } else {
      EXPECT_LT(v.position.x, 21.0);
    }
  }
  EXPECT_NEAR(c.medianMm, 3.0, 1.5);
}

TEST(SurfaceChange, A_mask_compared_with_itself_shows_no_change) {
  const ImageU8 m = shape(20, 20, 20, [](double i, double j, double k) { return std::hypot(i - 9, j - 10, k - 11) <= 6; });
  const SurfaceChange c = computeSurfaceChange(m, m);
  EXPECT_TRUE(c.vectors.empty());
  EXPECT_EQ(c.growthVoxels + c.shrinkVoxels, 0u);
}

TEST(SurfaceChange, Empty_disjoint_single_voxel_and_border_touching_masks_give_defined_results) {
  const ImageU8 empty = shape(10, 10, 10, [](double, double, double) { return false; });
  const ImageU8 a = shape(10, 10, 10, [](double i, double j, double k) { return i < 3 && j < 3 && k < 3; }); // at the border
  const ImageU8 b = shape(10, 10, 10, [](double i, double j, double k) { return i > 6 && j > 6 && k > 6; });
  const ImageU8 one = shape(10, 10, 10, [](double i, double j, double k) { return i == 5 && j == 5 && k == 5; });
  EXPECT_FALSE(computeSurfaceChange(empty, empty).message.empty());
  EXPECT_FALSE(computeSurfaceChange(empty, a).message.empty());
  const SurfaceChange disjoint = computeSurfaceChange(a, b);
  EXPECT_FALSE(disjoint.message.empty());
  EXPECT_GT(disjoint.growthVoxels, 0u);
  EXPECT_GT(disjoint.shrinkVoxels, 0u);
  EXPECT_TRUE(std::isfinite(disjoint.maxMm));
  const SurfaceChange single = computeSurfaceChange(one, a);
  EXPECT_TRUE(std::isfinite(single.medianMm));
  EXPECT_THROW(computeSurfaceChange(a, ImageU8(test::makeGeometry(9, 10, 10), 0)), InputError);
}
