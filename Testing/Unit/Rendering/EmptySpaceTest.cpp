// Empty-space structures against independent ground truth: brick distances against the
// chessboard distance computed directly, cell occupancy against sampling every cell, and
// leaping against marching every sample (bitwise) on rays that run along brick faces, graze
// edges and start inside the volume.
#include "Fixtures/TestFixtures.h"

#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Compositing.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <cstdlib>
#include <random>

using namespace tv;

namespace {

TransferFunctionTable thresholdTable(float from) {
  TransferFunction tf;
  tf.color = {{0, glm::dvec3(1.0)}, {100, glm::dvec3(1.0)}};
  tf.opacity = {{0, 0.0}, {double(from), 0.0}, {100, 0.8}};
  return TransferFunctionTable::build(tf, 0, 100);
}

} // namespace

TEST(EmptySpace, Brick_distances_are_the_chessboard_distance_to_the_nearest_visible_brick) {
  // Bricks of 4 on a 40 x 28 x 20 grid: 10 x 7 x 5 bricks, two of them visible.
  const Geometry g = test::makeGeometry(40, 28, 20);
  const ImageF v = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return (i == 5 && j == 5 && k == 5) || (i == 37 && j == 2 && k == 17) ? 100.f : 0.f;
  });
  const BrickMinMax bricks = BrickMinMax::build(v, 4);
  const std::vector<std::uint8_t> d = classifyBricks(bricks, thresholdTable(10));
  // Voxel (5,5,5) is read by brick (1,1,1) and, through the one-voxel overlap, by (1,1,1)
  // only (5 is not a brick start); voxel (37,2,17) by brick (9,0,4).
  const glm::ivec3 visible[2] = {{1, 1, 1}, {9, 0, 4}};
  for (int bk = 0; bk < bricks.bricks[2]; ++bk)
    for (int bj = 0; bj < bricks.bricks[1]; ++bj)
      for (int bi = 0; bi < bricks.bricks[0]; ++bi) {
        int expected = 255;
        for (const glm::ivec3& b : visible)
          expected = std::min(expected, std::max({std::abs(bi - b.x), std::abs(bj - b.y), std::abs(bk - b.z)}));
        ASSERT_EQ(expected, int(d[bricks.index(bi, bj, bk)])) << bi << "," << bj << "," << bk;
      }
}

TEST(EmptySpace, Visible_reach_is_the_chessboard_distance_to_the_nearest_empty_brick) {
  // A 36 x 28 x 24 grid in bricks of 4 (9 x 7 x 6): the reach of each
  // visible brick against the distance computed directly; empty bricks have reach 0, and a
  // grid with no empty brick has reach 255 everywhere.
  const Geometry g = test::makeGeometry(36, 28, 24);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(0.f, 1.f);
  // Scattered voxels, and a solid block whose inner bricks have visible bricks all around.
  const ImageF v = test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) {
    const bool block = i >= 8 && i < 28 && j >= 8 && j < 24 && k >= 4 && k < 20;
    return block || value(random) < 0.004f ? 100.f : 0.f;
  });
  const BrickMinMax bricks = BrickMinMax::build(v, 4);
  const std::vector<std::uint8_t> classes = classifyBricks(bricks, thresholdTable(10));
  const std::vector<std::uint8_t> reach = visibleReach(bricks, classes);
  int visible = 0, far = 0;
  for (int bk = 0; bk < bricks.bricks[2]; ++bk)
    for (int bj = 0; bj < bricks.bricks[1]; ++bj)
      for (int bi = 0; bi < bricks.bricks[0]; ++bi) {
        int expected = 0;
        if (classes[bricks.index(bi, bj, bk)] == 0) {
          ++visible;
          expected = 255;
          for (int ek = 0; ek < bricks.bricks[2]; ++ek)
            for (int ej = 0; ej < bricks.bricks[1]; ++ej)
              for (int ei = 0; ei < bricks.bricks[0]; ++ei)
                if (classes[bricks.index(ei, ej, ek)] != 0)
                  expected = std::min(expected, std::max({std::abs(bi - ei), std::abs(bj - ej), std::abs(bk - ek)}));
          far += expected > 1;
        }
        ASSERT_EQ(expected, int(reach[bricks.index(bi, bj, bk)])) << bi << "," << bj << "," << bk;
      }
  EXPECT_GT(visible, 20); // the block and the scattered voxels make bricks visible,
  EXPECT_GT(far, 0);      // the block's inner ones with visible bricks all around
  const ImageF full(g, 100.f);
  const BrickMinMax fullBricks = BrickMinMax::build(full, 4);
  for (std::uint8_t d : visibleReach(fullBricks, classifyBricks(fullBricks, thresholdTable(10)))) ASSERT_EQ(255, int(d));
}

TEST(EmptySpace, A_sample_in_the_transparent_start_classifies_as_the_lookup_does) {
  // TransparentStart lets a classification skip the TF lookup: for values (dense, and at
  // every entry boundary around the start) the skipped samples must be exactly those whose
  // lookup gives zero opacity, in the exact table and its step-corrected copy alike. A TF
  // opaque at its low end has no transparent start.
  for (const float from : {0.f, 0.02f, 10.f, 37.3f, 99.99f}) {
    const TransferFunctionTable table = thresholdTable(from);
    TransferFunctionTable step = table;
    for (glm::vec4& e : step.entries) e.a = correctedOpacity(e.a, 0.5f);
    const TransparentStart start({&table, &step});
    std::vector<float> values;
    for (int n = -100; n <= 20100; ++n) values.push_back(float(n) * 0.005f);
    const float atStart = table.lo + start.below / table.scale;
    for (int n = -64; n <= 64; ++n) values.push_back(std::nextafter(atStart + float(n) / table.scale * 0.25f, 0.f));
    int skipped = 0;
    for (const float x : values) {
      if (!start(x)) continue;
      ++skipped;
      ASSERT_EQ(0.f, table.lookup(x).a) << "value " << x << ", transparent below " << from;
      ASSERT_EQ(0.f, step.lookup(x).a) << "value " << x << ", transparent below " << from;
    }
    // Tight: every value two entries below the TF's last transparent point is skipped.
    for (const float x : values) {
      if (x < from - 2.f / table.scale) {
        ASSERT_TRUE(start(x)) << "value " << x << ", transparent below " << from;
      }
    }
    if (from >= 10.f) {
      EXPECT_GT(skipped, 1000);
    }
  }
  TransferFunction opaque;
  opaque.color = {{0, glm::dvec3(1.0)}, {100, glm::dvec3(1.0)}};
  opaque.opacity = {{0, 0.3}, {100, 0.8}};
  const TransferFunctionTable table = TransferFunctionTable::build(opaque, 0, 100);
  const TransparentStart none({&table});
  for (const float x : {-1e30f, -5.f, 0.f, 50.f}) EXPECT_FALSE(none(x));
}

TEST(EmptySpace, A_volume_with_nothing_visible_is_empty_everywhere) {
  const ImageF v(test::makeGeometry(9, 9, 9), 0.f);
  const BrickMinMax bricks = BrickMinMax::build(v, 4);
  for (std::uint8_t d : classifyBricks(bricks, thresholdTable(10))) EXPECT_EQ(255, int(d));
}

TEST(EmptySpace, Every_sample_with_opacity_lies_in_a_cell_marked_visible) {
  // Random values, then random sample points: wherever the table gives alpha > 0 the cell
  // must be marked (exactness), and a cell whose corners all classify to zero must not.
  const Geometry g = test::makeGeometry(13, 11, 7);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(0.f, 30.f);
  ImageF v(g, 0.f);
  for (float& x : v.voxels) x = value(random) < 24.f ? 0.f : value(random);
  const TransferFunctionTable table = thresholdTable(20);
  const CellOccupancy cells = CellOccupancy::build(v, table);
  const VolumeSampler<float> sampler(v);
  std::uniform_real_distribution<float> x(0.f, 12.f), y(0.f, 10.f), z(0.f, 6.f);
  int visibleSamples = 0;
  for (int n = 0; n < 200000; ++n) {
    const glm::vec3 q(x(random), y(random), z(random));
    const GridCell c = sampler.cell(q);
    if (table.lookup(sampler.trilinearAt(c)).a > 0.f || table.lookup(sampler.nearest(q)).a > 0.f) {
      ++visibleSamples;
      ASSERT_TRUE(cells.visible(c.base)) << q.x << "," << q.y << "," << q.z;
    }
  }
  EXPECT_GT(visibleSamples, 1000);
  int marked = 0;
  for (std::size_t n = 0; n < v.voxels.size(); ++n) marked += cells.visible(n);
  EXPECT_LT(marked, int(v.voxels.size())); // some cells are air
}

namespace {

/// Sparse random voxels (1 % set) on a grid not a multiple of any brick size.
ImageF sparseVolume(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  ImageF v(test::makeGeometry(37, 23, 17), 0.f);
  for (float& x : v.voxels) x = u(random) < 0.01f ? 100.f * u(random) : 0.f;
  return v;
}

/// Calls `check(lookup, size)` with the brick lookup of each brick size, after checking that
/// each skips something.
template <typename Check>
void forEachBrickLookup(const ImageF& v, const TransferFunctionTable& table, Check check) {
  for (int size : {2, 3, 4, 8}) {
    const BrickMinMax bricks = BrickMinMax::build(v, size);
    const std::vector<std::uint8_t> classes = classifyBricks(bricks, table);
    int empty = 0;
    for (std::uint8_t c : classes) empty += c != 0;
    EXPECT_GT(empty, 0) << size; // something is skipped
    check(BrickLookup(&bricks, &classes), size);
  }
}

} // namespace

TEST(EmptySpace, Cell_bits_of_a_float_volume_row_by_row_equal_the_per_cell_build) {
  // A float volume's bits are built 16 cells a vector per row (AVX-512 where it runs), rows
  // meeting in shared words; an int16 volume of the same values takes the per-cell loop.
  // Odd sizes: rows of 37 cells start anywhere in a word; the last column and row reuse x, y.
  for (const std::array<int, 3>& size : {std::array<int, 3>{37, 11, 9}, std::array<int, 3>{16, 13, 7}, std::array<int, 3>{32, 9, 6},
                                         std::array<int, 3>{17, 6, 4}, std::array<int, 3>{1, 7, 2}}) {
    const Geometry g = test::makeGeometry(std::size_t(size[0]), std::size_t(size[1]), std::size_t(size[2]));
    std::mt19937 random(11);
    std::uniform_int_distribution<int> value(0, 60);
    ImageF v(g, 0.f);
    Image<std::int16_t> w(g, 0);
    for (std::size_t n = 0; n < v.voxels.size(); ++n) {
      const int x = value(random) < 45 ? 0 : value(random);
      v.voxels[n] = float(x);
      w.voxels[n] = std::int16_t(x);
    }
    const TransferFunctionTable table = thresholdTable(20);
    const CellOccupancy rows = CellOccupancy::build(v, table), cells = CellOccupancy::build(w, table);
    int marked = 0;
    for (std::size_t n = 0; n < v.voxels.size(); ++n) marked += cells.visible(n);
    EXPECT_GT(marked, int(v.voxels.size()) / 20) << size[0];
    EXPECT_LT(marked, int(v.voxels.size())) << size[0];
    EXPECT_EQ(rows.bits, cells.bits) << size[0] << " x " << size[1] << " x " << size[2];
  }
}

TEST(EmptySpace, Cell_bits_built_past_empty_bricks_equal_those_built_from_every_cell) {
  // The build that skips cells in empty bricks must mark exactly the cells the full build marks.
  const ImageF v = sparseVolume(11);
  const TransferFunctionTable table = thresholdTable(20);
  const CellOccupancy all = CellOccupancy::build(v, table);
  int marked = 0;
  for (std::size_t n = 0; n < v.voxels.size(); ++n) marked += all.visible(n);
  EXPECT_GT(marked, 100);
  forEachBrickLookup(v, table, [&](const BrickLookup& lookup, int size) {
    EXPECT_EQ(CellOccupancy::build(v, table, &lookup).bits, all.bits) << "bricks of " << size;
  });
}

TEST(EmptySpace, Gradients_built_only_near_visible_bricks_equal_the_full_build_bitwise) {
  // The build past empty bricks computes the corners of cells in bricks that may be visible;
  // every other voxel has no neighbour of non-zero opacity, so its full gradient is 0 too: the
  // two builds must be equal everywhere.
  const ImageF v = sparseVolume(13);
  const TransferFunctionTable table = thresholdTable(20);
  const GradientVolume all = GradientVolume::build(v, table);
  int nonZero = 0;
  for (const glm::vec3& d : all.gradients) nonZero += d != glm::vec3(0.f);
  EXPECT_GT(nonZero, 500);
  forEachBrickLookup(v, table, [&](const BrickLookup& lookup, int size) {
    const GradientVolume sparse = GradientVolume::build(v, table, &lookup);
    ASSERT_EQ(sparse.gradients.size(), all.gradients.size());
    for (std::size_t n = 0; n < v.voxels.size(); ++n)
      ASSERT_EQ(sparse.gradients[n], all.gradients[n]) << "voxel " << n << ", bricks of " << size;
  });
}

TEST(EmptySpace, Gradients_are_central_differences_of_the_looked_up_opacity_for_every_voxel_type) {
  // Second method: each voxel's 0.5 (alpha(+1) - alpha(-1)) per axis, clamped at the borders,
  // from TransferFunctionTable::lookup one voxel at a time. The build classifies 8 voxels at a
  // time and writes 8 gradients at a time inside rows (AVX2 where the CPU has it): rows of 29
  // (not a multiple of 8), values across the whole table and past both ends, 16-bit voxels
  // converted first. Must be equal bit for bit (the build past empty bricks equals this one:
  // the test above).
  const Geometry g = test::makeGeometry(29, 13, 11);
  auto value = [](std::size_t i, std::size_t j, std::size_t k) { return float((i * 37 + j * 11 + k * 5) % 113) - 6.f; };
  const ImageF f = test::makeVolume(g, value);
  Image<std::int16_t> s16;
  s16.geometry = g;
  for (float x : f.voxels) s16.voxels.push_back(std::int16_t(x));
  const TransferFunctionTable table = thresholdTable(20);
  auto expectCentralDifferences = [&](const auto& image, const GradientVolume& built, const char* what) {
    const int n[3] = {29, 13, 11};
    auto alpha = [&](int i, int j, int k) {
      i = std::clamp(i, 0, n[0] - 1), j = std::clamp(j, 0, n[1] - 1), k = std::clamp(k, 0, n[2] - 1);
      return table.lookup(float(image.voxels[std::size_t(i + n[0] * (j + n[1] * k))])).a;
    };
    int nonZero = 0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const glm::vec3 want = 0.5f * glm::vec3(alpha(i + 1, j, k) - alpha(i - 1, j, k), alpha(i, j + 1, k) - alpha(i, j - 1, k),
                                                   alpha(i, j, k + 1) - alpha(i, j, k - 1));
          nonZero += want != glm::vec3(0.f);
          ASSERT_EQ(built.gradients[std::size_t(i + n[0] * (j + n[1] * k))], want) << what << " voxel " << i << "," << j << "," << k;
        }
    EXPECT_GT(nonZero, 2000) << what;
  };
  expectCentralDifferences(f, GradientVolume::build(f, table), "float");
  expectCentralDifferences(s16, GradientVolume::build(s16, table), "int16");
}

TEST(EmptySpace, Leaping_is_exact_for_rays_along_brick_faces_grazing_edges_and_from_inside) {
  // Sparse blobs; views straight along the axes (direction components exactly 0, rays on
  // brick faces), a diagonal one through brick edges and corners, and a camera inside.
  const Geometry g = test::makeGeometry(48, 40, 36);
  const ImageF v = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const bool a = i >= 8 && i <= 12 && j >= 8 && j <= 16 && k >= 4 && k <= 9;
    const bool b = (i - 30) * (i - 30) + (j - 25) * (j - 25) + (k - 20) * (k - 20) < 40;
    return a || b ? 100.f : (i + j + k) % 7 == 0 ? 15.f : 0.f;
  });
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.color = {{0, glm::dvec3(0.9, 0.7, 0.6)}, {100, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{0, 0.0}, {20, 0.0}, {100, 0.7}};
  r.width = r.height = 40;
  const glm::dvec3 centre(23.5, 19.5, 17.5);
  const Camera cameras[] = {Camera::orbit(centre, 150, 0, 0, 30), Camera::orbit(centre, 150, 90, 0, 30),
                            Camera::orbit(centre, 150, 0, 90, 30), Camera::orbit(centre, 150, 45, 35.26, 30),
                            Camera::orbit(centre, 6, 30, 20, 80)};
  for (IlluminationModel model : {IlluminationModel::None, IlluminationModel::Phong}) {
    r.model = model;
    for (const Camera& c : cameras) {
      r.camera = c;
      EffectGraph graph;
      r.rayCast.emptySpaceSkipping = false;
      const RenderResult full = renderVolume(r, graph);
      r.rayCast.emptySpaceSkipping = true;
      for (int brick : {2, 4, 8}) {
        r.rayCast.brickSize = brick;
        const RenderResult leaped = renderVolume(r, graph);
        EXPECT_LT(leaped.samples, full.samples);
        for (std::size_t n = 0; n < full.color.size(); ++n) {
          ASSERT_EQ(full.color[n], leaped.color[n]) << "pixel " << n << " brick " << brick;
          ASSERT_EQ(full.depth[n], leaped.depth[n]) << "pixel " << n << " brick " << brick;
        }
      }
    }
  }
}

TEST(EmptySpace, Rays_outside_the_projected_box_miss_it_and_a_camera_inside_keeps_every_pixel) {
  // Every pixel outside the box's projected rectangle is checked against the slab test.
  const Geometry g = test::makeGeometry(30, 20, 10, {1.0, 1.5, 2.0}, {-5, 3, 7});
  const IndexSpace space = IndexSpace::of(g);
  const std::array<glm::dvec3, 8> corners = g.cornerCentres();
  const glm::dvec3 centre = g.indexToWorld(space.boxHi * 0.5);
  int outside = 0;
  for (const auto& [distance, azimuth, elevation] : std::vector<std::array<double, 3>>{{90, 0, 0}, {60, 37, 21}, {45, 200, -60}, {200, 90, 89}, {35, 10, 5}}) {
    const Camera camera = Camera::orbit(centre, distance, azimuth, elevation, 30.0);
    const Camera::PixelRays rays = camera.pixelRays(64, 48);
    const Camera::PixelRays::Rect rect = rays.bounds(corners);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        if (rect.contains(x, y)) continue;
        ++outside;
        const Ray ray = rays(x, y);
        ASSERT_TRUE(intersectBox(space.point(ray.origin), space.vector(ray.direction), glm::dvec3(0.0), space.boxHi).empty())
            << "pixel " << x << "," << y << " at distance " << distance;
      }
  }
  EXPECT_GT(outside, 1000); // the far views leave most pixels outside
  // Inside the box no projection bounds it: every pixel is kept.
  const Camera inside = Camera::orbit(centre, 3, 10, 10, 30.0);
  const Camera::PixelRays::Rect all = inside.pixelRays(64, 48).bounds(corners);
  EXPECT_TRUE(all.x0 == 0 && all.y0 == 0 && all.x1 == 64 && all.y1 == 48);
}
