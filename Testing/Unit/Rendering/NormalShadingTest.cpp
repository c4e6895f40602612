// Per-voxel normals and the per-frame shading table against independent values: the
// encoding against the vectors it encodes, table entries against the per-sample
// Blinn-Phong kernel (BlinnPhong.h), voxel normals against the analytic gradient of a
// linear field on an anisotropic grid, and the on-the-fly codes against the cached volume.
#include "Fixtures/TestFixtures.h"

#include "Rendering/EffectGraph.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayCaster.h"
#include "Rendering/Shading/NormalShading.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

using namespace tv;

namespace {

double angleDeg(const glm::vec3& a, const glm::vec3& b) {
  return glm::degrees(std::acos(std::clamp(double(glm::dot(glm::normalize(a), glm::normalize(b))), -1.0, 1.0)));
}

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  glm::vec3 v;
  do v = glm::vec3(n(rng), n(rng), n(rng));
  while (glm::dot(v, v) < 1e-6f);
  return glm::normalize(v);
}

/// A cell at base 0 whose corners sit at offsets 0..7 (x: 1, y: 2, z: 4).
GridCell testCell(float fx, float fy, float fz) {
  GridCell c;
  c.dx = 1;
  c.dy = 2;
  c.dz = 4;
  c.fx = fx;
  c.fy = fy;
  c.fz = fz;
  return c;
}

/// A cell whose 8 corners all read `code`.
glm::vec3 shadeUniform(const ShadingTable& t, const glm::vec3& albedo, std::uint16_t code, const glm::vec3& reaching) {
  return t.shade(albedo, testCell(0.3f, 0.6f, 0.8f), [code](std::size_t) { return code; }, reaching);
}

} // namespace

TEST(NormalShading, Encoding_keeps_every_direction_within_0_7_degrees_and_axes_exact) {
  std::mt19937 rng(7);
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    const glm::vec3 v = randomUnit(rng);
    worst = std::max(worst, angleDeg(decodeNormal(encodeNormal(v)), v));
  }
  EXPECT_LT(worst, 0.7); // 0.63 measured; 0.95 with plain rounding in the folded square
  for (const glm::vec3& axis : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                                glm::vec3(0, 0, -1)}) {
    const glm::vec3 d = decodeNormal(encodeNormal(axis));
    EXPECT_NEAR(glm::length(d - axis), 0.f, 1e-6f) << axis.x << " " << axis.y << " " << axis.z;
  }
  // Length does not matter; nothing, or nothing finite, has no normal.
  EXPECT_EQ(encodeNormal(glm::vec3(0, 0, 1e-20f)), encodeNormal(glm::vec3(0, 0, 5)));
  EXPECT_EQ(encodeNormal(glm::vec3(0.f)), kNoNormal);
  EXPECT_EQ(encodeNormal(glm::vec3(std::nanf(""), 0, 1)), kNoNormal);
  EXPECT_EQ(decodeNormal(kNoNormal), glm::vec3(0.f));
  for (std::size_t code = 0; code < kNoNormal; code += 97) EXPECT_NEAR(glm::length(decodeNormal(std::uint16_t(code))), 1.f, 1e-6f);
}

TEST(NormalShading, A_table_entry_is_the_Blinn_Phong_shade_of_its_direction) {
  // Two lights, one grazing the view direction, coloured (three channels per row) and grey
  // (one); the per-sample kernel is the reference (its half vector for the same view direction).
  const glm::vec3 toEye = glm::normalize(glm::vec3(0.2f, -1.f, 0.3f));
  const glm::vec3 key = glm::normalize(glm::vec3(0.5f, -1.f, 0.8f)), grazing = glm::normalize(glm::cross(toEye, glm::vec3(0, 0, 1)));
  for (bool grey : {false, true}) {
    const std::vector<ShadingLight> lights = {{key, grey ? glm::vec3(0.9f) : glm::vec3(1.f, 0.9f, 0.8f)},
                                              {grazing, grey ? glm::vec3(0.4f) : glm::vec3(0.2f, 0.3f, 0.9f)}};
    BlinnPhongSettings s;
    s.shininess = 24;
    const ShadingTable table = ShadingTable::build(lights, toEye, s);
    ASSERT_EQ(table.grey, grey);
    ASSERT_EQ(grey ? table.greyRows.size() : table.entries.size(), kNormalCodes);
    const glm::vec3 albedo(0.8f, 0.5f, 0.3f), reaching(1.f, 0.7f, 0.4f);
    std::mt19937 rng(3);
    for (int n = 0; n < 5000; ++n) {
      const std::uint16_t code = encodeNormal(randomUnit(rng));
      const glm::vec3 normal = decodeNormal(code);
      // blinnPhong takes a gradient: the normal is its negation.
      const glm::vec3 expected = blinnPhong(albedo, -normal, toEye, lights.data(), lights.size(), s, reaching);
      const glm::vec3 got = shadeUniform(table, albedo, code, reaching);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], expected[c], 2e-5f) << "code " << code << (grey ? " grey" : " colour");
    }
    // No normal: ambient only, as the kernel gives for a zero gradient.
    const glm::vec3 flat = shadeUniform(table, albedo, kNoNormal, reaching);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(flat[c], albedo[c] * float(s.ambient));
    for (const ShadingTable::Entry& e : table.entries)
      for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(e.diffuse[c]) && std::isfinite(e.specular[c]));
    for (const ShadingTable::Row& row : table.greyRows)
      for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(row[c]));
  }
}

TEST(NormalShading, Corners_without_a_normal_leave_the_shade_of_the_others) {
  const std::vector<ShadingLight> lights = {{glm::vec3(0, 0, 1), glm::vec3(1.f)}};
  const ShadingTable table = ShadingTable::build(lights, glm::vec3(0, 0, 1), BlinnPhongSettings{});
  const glm::vec3 albedo(0.5f), reaching(1.f);
  const std::uint16_t up = encodeNormal(glm::vec3(0.3f, 0.f, 1.f));
  const GridCell c = testCell(0.25f, 0.5f, 0.9f);
  // The upper four corners (offset >= 4) have no normal: a homogeneous layer above a surface.
  const glm::vec3 half = table.shade(albedo, c, [&](std::size_t o) { return o >= 4 ? kNoNormal : up; }, reaching);
  const glm::vec3 full = shadeUniform(table, albedo, up, reaching);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(half[k], full[k], 1e-6f);
}

TEST(NormalShading, Voxel_normals_follow_the_analytic_gradient_on_an_anisotropic_grid) {
  // f = 2x - 3y + 5z in world mm, on spacing (1, 2, 0.5): grad f = (2, -3, 5), normal -grad.
  const Geometry g = test::makeGeometry(12, 10, 14, {1.0, 2.0, 0.5});
  const ImageF v = test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) {
    return float(2.0 * double(i) * 1.0 - 3.0 * double(j) * 2.0 + 5.0 * double(k) * 0.5);
  });
  const NormalVolume normals = NormalVolume::build(v);
  const glm::vec3 expected = -glm::normalize(glm::vec3(2, -3, 5));
  const VolumeSampler<float> sampler(v);
  const glm::mat3 toWorld = IndexSpace::of(g).indexGradientToWorld;
  for (int k = 1; k < 13; ++k)
    for (int j = 1; j < 9; ++j)
      for (int i = 1; i < 11; ++i) {
        const std::size_t n = std::size_t(i) + 12 * (std::size_t(j) + 10 * std::size_t(k));
        ASSERT_LT(angleDeg(decodeNormal(normals.codes[n]), expected), 0.5) << i << " " << j << " " << k;
        ASSERT_EQ(voxelNormalCode(sampler, toWorld, n), normals.codes[n]);
      }
  // A homogeneous volume has no normals at all.
  const ImageF flat(g, 7.f);
  for (std::uint16_t c : NormalVolume::build(flat).codes) ASSERT_EQ(c, kNoNormal);
}

namespace {

/// A ball of radius 9 with a wavy interior on anisotropic voxels, empty around it.
ImageF wavyBall() {
  const Geometry g = test::makeGeometry(30, 26, 22, {1.0, 1.2, 0.9});
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const double r = std::hypot(double(i) - 15, double(j) - 12, double(k) - 11);
    return float(r < 9 ? 80 + 10 * std::sin(0.9 * double(i + 2 * j)) : 0);
  });
}

/// Blinn-Phong of the wavy ball at 40 x 40, its opacity ramping from 0 at 40 to `top` at 90.
RenderRequest wavyBallRequest(const ImageF& v, double top) {
  RenderRequest r;
  r.volume = &v;
  r.model = IlluminationModel::Phong;
  r.transferFunction.color = {{0, glm::dvec3(0.9, 0.7, 0.5)}};
  r.transferFunction.opacity = {{0, 0.0}, {40, 0.0}, {90, top}};
  r.camera = Camera::orbit(glm::dvec3(14, 15, 10), 90, 40, 20);
  r.width = r.height = 40;
  return r;
}

} // namespace

TEST(NormalShading, Normals_computed_per_corner_give_the_cached_volumes_image_bit_for_bit) {
  const ImageF v = wavyBall();
  RenderRequest r = wavyBallRequest(v, 0.9);
  for (const glm::dvec3 colour : {glm::dvec3(0.5, 0.6, 1.0), glm::dvec3(0.6)}) {
  r.lights = {RenderLight{}, RenderLight{30, 20, colour, 0.7}};
  EffectGraph graph;
  std::vector<std::string> built;
  RayCastInputs in;
  in.table = &graph.table(r, built);
  const ShadingTable shading = ShadingTable::build(worldLights(r.lights, r.camera), glm::vec3(-r.camera.forward()), r.phong);
  in.shading = &shading;
  RenderResult onTheFly, cached;
  castRays(r, in, onTheFly);
  in.normals = &graph.normals(r, built);
  castRays(r, in, cached);
  std::size_t lit = 0;
  for (std::size_t n = 0; n < cached.color.size(); ++n) {
    ASSERT_EQ(cached.color[n], onTheFly.color[n]) << n;
    lit += cached.color[n].a > 0.5f;
  }
  EXPECT_GT(lit, 100u); // the ball is in view
  EXPECT_EQ(shading.grey, colour.r == colour.b);
  }
}

TEST(NormalShading, The_AVX2_build_of_the_ray_loop_gives_the_baseline_image_within_rounding) {
  // RayCaster.cpp compiles its tile loop twice and picks AVX2+FMA where the CPU has it;
  // TV_RAYCAST_BASELINE forces the baseline. A fused multiply-add rounds once where the
  // baseline rounds twice, so pixels may differ in the last bits, never by more.
  const ImageF v = wavyBall();
  const RenderRequest r = wavyBallRequest(v, 0.3); // semi-transparent: long rays
  EffectGraph graph;
  const RenderResult chosen = renderVolume(r, graph);
  setenv("TV_RAYCAST_BASELINE", "1", 1);
  const RenderResult baseline = renderVolume(r, graph);
  unsetenv("TV_RAYCAST_BASELINE");
  float worst = 0.f;
  std::size_t seen = 0;
  for (std::size_t n = 0; n < baseline.color.size(); ++n) {
    const glm::vec4 d = glm::abs(chosen.color[n] - baseline.color[n]);
    worst = std::max({worst, d.r, d.g, d.b, d.a});
    seen += baseline.color[n].a > 0.2f;
  }
  EXPECT_LT(worst, 1e-5f); // rounding in float sums over a ray
  EXPECT_GT(seen, 100u);   // the ball is in view
  EXPECT_EQ(chosen.samples, baseline.samples); // the same samples taken
}
