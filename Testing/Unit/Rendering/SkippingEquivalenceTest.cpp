// The speed-ups of the slice-based models and of the SH build skip work only where it cannot
// change the image: each image is compared with the same render without empty-space
// skipping (every slice, every pixel and texel, every SH grid point computed), and the
// optical-depth table with the closed form of the opacity correction.
#include "Fixtures/TestFixtures.h"

#include "Rendering/Compositing.h"
#include "Rendering/Illumination/Slicing/OpticalDepthTable.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/VisibilityRays.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

/// A ball of material and a slab below it in a box mostly of empty space: slices before and
/// after the material, pixels and light texels that cross only air, bricks to leap over.
ImageF ballAndSlabInAir() {
  return test::makeVolume(test::makeGeometry(72, 64, 56, {1, 1, 1.25}), [](std::size_t i, std::size_t j, std::size_t k) {
    if (k >= 8 && k < 12 && i > 10 && i < 60) return 80.f;                                          // slab
    if (std::hypot(double(i) - 40, double(j) - 30, double(k) - 30) < 10) return 60.f + float(i % 5); // ball
    return 0.f;
  });
}

/// The same scene on 73 x 65 x 57 voxels: at sh_scale 0.25 every SH grid point lies on a
/// voxel, four voxels apart (the rows of RowRays).
ImageF ballAndSlabOnTheGrid() {
  return test::makeVolume(test::makeGeometry(73, 65, 57, {1, 1, 1.25}), [](std::size_t i, std::size_t j, std::size_t k) {
    if (k >= 8 && k < 12 && i > 10 && i < 60) return 80.f;
    if (std::hypot(double(i) - 40, double(j) - 30, double(k) - 30) < 10) return 60.f + float(i % 5);
    return 0.f;
  });
}

RenderRequest request(const ImageF& v, IlluminationModel model, double lightAzimuth) {
  RenderRequest r;
  r.volume = &v;
  r.model = model;
  r.transferFunction.color = {{0, glm::dvec3(0.9, 0.7, 0.6)}, {100, glm::dvec3(0.9, 0.8, 0.7)}};
  r.transferFunction.opacity = {{0, 0.0}, {40, 0.0}, {60, 0.5}, {100, 0.9}};
  r.camera = Camera::orbit(glm::dvec3(36, 32, 35), 170, 25, 20);
  r.lights = {RenderLight{lightAzimuth, 25, glm::dvec3(1.0), 1.0}};
  r.width = r.height = 64;
  r.sphericalHarmonics.samples = 32;
  r.halfAngle.slices = r.directionalOcclusion.slices = r.multidirectionalOcclusion.slices = 160;
  return r;
}

/// Largest difference of any channel between two images of the same size.
double largestDifference(const RenderResult& a, const RenderResult& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.color.size(); ++n)
    for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(a.color[n][c] - b.color[n][c])));
  return d;
}

} // namespace

TEST(SkippingEquivalence, Slice_models_draw_the_same_image_with_and_without_empty_space_skipping) {
  const ImageF v = ballAndSlabInAir();
  // Light 40 degrees off the view (front to back) and behind the volume (half angle composites
  // back to front there).
  for (double lightAzimuth : {40.0, 170.0})
    for (IlluminationModel model : {IlluminationModel::HalfAngle, IlluminationModel::DirectionalOcclusion,
                                    IlluminationModel::MultidirectionalOcclusion}) {
      RenderRequest r = request(v, model, lightAzimuth);
      EffectGraph skipping, plain;
      const RenderResult fast = renderVolume(r, skipping);
      r.rayCast.emptySpaceSkipping = false;
      const RenderResult reference = renderVolume(r, plain);
      ASSERT_EQ(fast.color.size(), reference.color.size());
      double alpha = 0;
      for (const glm::vec4& c : reference.color) alpha = std::max(alpha, double(c.a));
      EXPECT_GT(alpha, 0.5) << fast.model; // the scene is in view
      // Rounding only (the blur of full light sums to 1 within float rounding).
      EXPECT_LT(largestDifference(fast, reference), 1e-4) << fast.model << " light azimuth " << lightAzimuth;
      EXPECT_LT(fast.samples, reference.samples) << fast.model; // and it skipped something
    }
}

TEST(SkippingEquivalence, SH_lighting_projected_only_near_material_draws_the_same_image) {
  const ImageF v = ballAndSlabInAir();
  RenderRequest r = request(v, IlluminationModel::SphericalHarmonics, 40);
  r.rayCast.stepMm = 0.5;
  EffectGraph skipping, plain;
  const RenderResult fast = renderVolume(r, skipping);
  r.rayCast.emptySpaceSkipping = false;
  const RenderResult reference = renderVolume(r, plain);
  double lit = 0;
  for (const glm::vec4& c : reference.color) lit = std::max(lit, double(c.r));
  EXPECT_GT(lit, 0.1);
  EXPECT_LT(largestDifference(fast, reference), 1e-4);
}

namespace {

/// The empty-space structures an SH build reads, under the request's TF on [0, 100].
struct SkipStructures {
  TransferFunctionTable table;
  BrickMinMax bricks;
  std::vector<std::uint8_t> classes;
  BrickLookup lookup;
  CellOccupancy cells;
  SkipStructures(const ImageF& v, const RenderRequest& r)
      : table(TransferFunctionTable::build(r.transferFunction, 0, 100)), bricks(BrickMinMax::build(v, 8)),
        classes(classifyBricks(bricks, table)), lookup(&bricks, &classes), cells(CellOccupancy::build(v, table, &lookup)) {}
  SkipStructures(const SkipStructures&) = delete; // `lookup` points into the members
};

/// The SH march's inputs for a volume: 21 directions (a part-filled batch of lanes), steps
/// growing by 1.15 from 0.5 mm out to 40 mm, the build's stop depth.
struct MarchSetup {
  std::vector<float> directions, middles, lengths;
  VisibilityRays rays;
  MarchSetup(const ImageF& v, const CellOccupancy& cells, const OpticalDepthTable& depth) {
    for (const glm::dvec3& w : sh::sphereDirections(21))
      for (int a = 0; a < 3; ++a) directions.push_back(float(w[a]) / float(v.geometry.spacing[std::size_t(a)]));
    for (double t = 1, h = 0.5; t < 40; t += h, h *= 1.15) {
      middles.push_back(float(t + 0.5 * h));
      lengths.push_back(float(h));
    }
    rays.voxels = v.voxels.data();
    rays.nx = int(v.geometry.size[0]), rays.ny = int(v.geometry.size[1]), rays.nz = int(v.geometry.size[2]);
    rays.cellBits = cells.bits.data();
    rays.directions = directions.data();
    rays.directionCount = int(directions.size() / 3);
    rays.stepMiddles = middles.data(), rays.stepLengths = lengths.data(), rays.stepCount = int(middles.size());
    rays.stopDepth = float(-std::log(1e-3));
    rays.sigma = depth.entries().data();
    const TransferFunctionTable::View& view = depth.view();
    rays.lo = view.lo, rays.scale = view.scale, rays.last = view.last, rays.lastLow = view.lastLow, rays.next = view.next;
  }
  MarchSetup(const MarchSetup&) = delete; // `rays` points into the vectors
};

} // namespace

TEST(SkippingEquivalence, SH_visibility_marched_past_empty_cells_eight_rays_at_a_time_equals_the_scalar_march) {
  // With cell bits the build skips zero-opacity cells and, where the CPU has AVX2, marches
  // eight directions at once; without them it is the scalar march over bricks. Same steps and
  // blends: the coefficients may differ only by the rounding of fused multiply-adds.
  const ImageF v = ballAndSlabInAir();
  const RenderRequest r = request(v, IlluminationModel::SphericalHarmonics, 40);
  const SkipStructures skip(v, r);
  const auto& [table, bricks, classes, lookup, cells] = skip;
  SphericalHarmonicsSettings s;
  s.samples = 60; // not a multiple of eight: a part-filled batch of lanes
  const ShVolume fast = ShVolume::build(v, table, lookup, s, silentProgress(), &cells);
  const ShVolume scalar = ShVolume::build(v, table, lookup, s);
  ASSERT_EQ(fast.values.size(), scalar.values.size());
  double largest = 0, shadowed = 0;
  for (std::size_t n = 0; n < fast.values.size(); ++n) largest = std::max(largest, double(std::abs(fast.values[n] - scalar.values[n])));
  for (std::size_t n = 0; n < scalar.values.size(); n += std::size_t(scalar.coefficients))
    shadowed = std::max(shadowed, double(scalar.values[0] - scalar.values[n])); // some points see material
  EXPECT_GT(shadowed, 0.5);
  EXPECT_LT(largest, 1e-4);
}

TEST(SkippingEquivalence, SH_visibility_with_corner_pairs_per_gather_equals_the_eight_gathers_bit_for_bit) {
  // The AVX-512 march reads each x-neighbour pair of corners (and of optical-depth entries)
  // as one 64-bit gather element; the values and the arithmetic are the AVX2 march's.
  if (!VisibilityRays::available() || !VisibilityRays::wideAvailable()) GTEST_SKIP() << "no AVX-512 here";
  const ImageF v = ballAndSlabInAir();
  const RenderRequest r = request(v, IlluminationModel::SphericalHarmonics, 40);
  const SkipStructures skip(v, r);
  const auto& [table, bricks, classes, lookup, cells] = skip;
  const OpticalDepthTable depth(table);
  MarchSetup setup(v, cells, depth);
  VisibilityRays& rays = setup.rays;
  VisibilityRays eight = rays;
  eight.pairGathers = false;
  std::vector<float> a(std::size_t(rays.directionCount)), b(a.size());
  int compared = 0, shadowed = 0;
  for (float z = 0; z <= float(rays.nz - 1); z += 3.7f)
    for (float y = 0; y <= float(rays.ny - 1); y += 2.9f)
      for (float x = 0; x <= float(rays.nx - 1); x += 3.3f) {
        rays.march(x, y, z, a.data());
        eight.march(x, y, z, b.data());
        for (std::size_t d = 0; d < a.size(); ++d) {
          ASSERT_EQ(a[d], b[d]) << x << " " << y << " " << z << " direction " << d;
          shadowed += a[d] > 0.f;
          ++compared;
        }
      }
  EXPECT_GT(shadowed, compared / 20); // rays that cross material
}

TEST(SkippingEquivalence, SH_visibility_of_rows_of_grid_points_on_voxels_equals_the_scalar_march) {
  // Grid points on voxels march eight at once from tabulated cell offsets and weights
  // (RowRays); the build with them equals the scalar march over bricks, and each row's depths
  // equal the per-point march's, for every lane pattern of a row.
  const ImageF v = ballAndSlabOnTheGrid();
  const RenderRequest r = request(v, IlluminationModel::SphericalHarmonics, 40);
  const SkipStructures skip(v, r);
  const auto& [table, bricks, classes, lookup, cells] = skip;
  SphericalHarmonicsSettings s;
  s.samples = 60;
  const ShVolume fast = ShVolume::build(v, table, lookup, s, silentProgress(), &cells);
  const ShVolume scalar = ShVolume::build(v, table, lookup, s);
  ASSERT_EQ(fast.values.size(), scalar.values.size());
  EXPECT_EQ(fast.volumeToSh, glm::vec3(0.25f));
  double largest = 0, shadowed = 0;
  for (std::size_t n = 0; n < fast.values.size(); ++n) largest = std::max(largest, double(std::abs(fast.values[n] - scalar.values[n])));
  for (std::size_t n = 0; n < scalar.values.size(); n += std::size_t(scalar.coefficients))
    shadowed = std::max(shadowed, double(scalar.values[0] - scalar.values[n]));
  EXPECT_GT(shadowed, 0.5);
  EXPECT_LT(largest, 1e-4);

  for (int spacing = 1; spacing <= 4; ++spacing) {
    if (!RowRays::available(spacing)) GTEST_SKIP() << "no AVX-512 and BMI2 here";
    const OpticalDepthTable depth(table);
    MarchSetup setup(v, cells, depth);
    const VisibilityRays& rays = setup.rays;
    const RowRays row(rays, spacing);
    const std::size_t count = std::size_t(rays.directionCount);
    std::vector<float> eight(8 * count, -1.f), one(count);
    double worst = 0;
    int compared = 0, crossing = 0;
    // No direction of these 21 is parallel to x = const: the upper x face marches in rows too;
    // some are parallel to y = const and z = const (a zero component): those faces are left to
    // the point march.
    EXPECT_EQ(row.lastStart(0), rays.nx - 1);
    EXPECT_EQ(row.lastStart(1), rays.ny - 2);
    EXPECT_EQ(row.lastStart(2), rays.nz - 2);
    for (int k = 0; k <= row.lastStart(2); k += 4)
      for (int j = 0; j <= row.lastStart(1); j += 3)
        for (int i = 0; i + 7 * spacing <= row.lastStart(0); i += 7) {
          const unsigned lanes = (i + j + k) % 3 == 0 ? 0xffu : 0xa5u ^ unsigned(i + j + k); // full rows and patterns
          row.march(i, j, k, lanes, eight.data());
          for (int l = 0; l < 8; ++l) {
            if (!((lanes >> l) & 1u)) continue;
            rays.march(float(i + spacing * l), float(j), float(k), one.data());
            for (std::size_t d = 0; d < count; ++d) {
              worst = std::max(worst, double(std::abs(eight[std::size_t(l) * count + d] - one[d])) / (1.0 + double(one[d])));
              crossing += one[d] > 0.f;
              ++compared;
            }
          }
        }
    EXPECT_LT(worst, 1e-4) << "spacing " << spacing;
    EXPECT_GT(crossing, compared / 20) << "spacing " << spacing;
  }
}

TEST(SkippingEquivalence, SH_projection_of_the_visibility_equals_the_sum_in_double_precision) {
  // projectVisibility (AVX-512 with a polynomial exp where it runs): c += sum_d exp(-depth_d) w Y_d,
  // for depths from 0 to beyond the rays' stop, 1 to 16 coefficients and a part-filled last batch.
  const std::vector<glm::dvec3> directions = sh::sphereDirections(61);
  std::vector<float> depth, basis;
  for (std::size_t d = 0; d < directions.size(); ++d) {
    depth.push_back(d % 7 == 0 ? 0.f : float(d) * 0.137f + (d % 3 == 0 ? 20.f : 0.f));
    const sh::Coefficients y = sh::evaluate(directions[d]);
    for (int b = 0; b < 16; ++b) basis.push_back(float(y[std::size_t(b)]));
  }
  for (int coefficients : {1, 4, 9, 16}) {
    std::vector<float> rows; // the basis with `coefficients` values per direction
    for (std::size_t d = 0; d < directions.size(); ++d)
      for (int b = 0; b < coefficients; ++b) rows.push_back(basis[d * 16 + std::size_t(b)]);
    std::vector<float> c(std::size_t(coefficients), 0.25f);
    projectVisibility(depth.data(), int(directions.size()), rows.data(), coefficients, 0.2f, c.data());
    for (int b = 0; b < coefficients; ++b) {
      double expected = 0.25, magnitude = 0.25;
      for (std::size_t d = 0; d < directions.size(); ++d) {
        const double term = std::exp(-double(depth[d])) * 0.2 * double(rows[d * std::size_t(coefficients) + std::size_t(b)]);
        expected += term;
        magnitude += std::abs(term);
      }
      EXPECT_NEAR(c[std::size_t(b)], expected, 1e-6 * magnitude) << coefficients << " coefficients, " << b;
    }
  }
}

TEST(SkippingEquivalence, Optical_depth_table_gives_the_corrected_opacity_of_a_segment) {
  TransferFunction tf;
  tf.color = {{0, glm::dvec3(1.0)}, {1, glm::dvec3(1.0)}};
  tf.opacity = {{0, 0.0}, {0.5, 0.3}, {1, 0.999}};
  const TransferFunctionTable table = TransferFunctionTable::build(tf, 0, 1);
  const OpticalDepthTable depth(table);
  for (std::size_t e = 0; e < table.entries.size(); e += 97) {
    const float x = table.lo + float(e) / table.scale; // exactly on an entry
    const double a = double(table.entries[e].a);
    for (double length : {0.05, 0.7, 1.0, 3.5}) {
      const double expected = 1.0 - std::pow(1.0 - a, length); // (1 - alpha)^(L / 1 mm)
      EXPECT_NEAR(depth.segment(x, float(length)).a, expected, 2e-6 + 1e-5 * expected) << "alpha " << a << " length " << length;
    }
    EXPECT_NEAR(depth.perMm(x), -std::log1p(-std::min(a, 1.0 - 1e-12)), 1e-4 * (1 + a * 10)) << a;
  }
}
