// The sh-materials model: its coefficient volumes against analytic visibility, the scattering
// pass, the effect-graph keys and what a frame builds (the Cost rules of issue 21).
#include "Fixtures/TestFixtures.h"

#include "Rendering/Illumination/ShMaterials/CoefficientVolumes.h"
#include "Rendering/Illumination/ShMaterials/Scattering.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tv;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Opaque material (value 100) below z = `floor`, air above; 24 x 24 x 16 voxels of 1 mm.
ImageF slab(double floor) {
  return test::makeVolume(test::makeGeometry(24, 24, 16), [=](std::size_t, std::size_t, std::size_t k) { return double(k) < floor ? 100.f : 0.f; });
}

TransferFunction opaqueAbove50(const glm::dvec3& colour) {
  TransferFunction tf;
  tf.color = {{0, colour}};
  tf.opacity = {{0, 0.0}, {50, 0.0}, {60, 1.0}};
  return tf;
}

ShmCoefficients project(const ImageF& v, const TransferFunction& tf, ShMaterialsSettings s) {
  const TransferFunctionTable table = TransferFunctionTable::build(tf, 0, 100);
  return ShmCoefficients::build(v, table, BrickLookup(nullptr, nullptr), s);
}

const float* at(const ShmCoefficients& c, int i, int j, int k) {
  return &c.values[(std::size_t(i) + std::size_t(c.size[0]) * (std::size_t(j) + std::size_t(c.size[1]) * std::size_t(k))) * std::size_t(c.stride())];
}

RenderRequest ballRequest(const ImageF& ball) {
  RenderRequest r;
  r.volume = &ball;
  r.model = IlluminationModel::ShMaterials;
  r.transferFunction.color = {{0, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 0.8}};
  r.width = r.height = 24;
  r.camera = Camera::orbit(glm::dvec3(16), 120, 0, 15);
  r.shMaterials.samples = 16;
  r.shMaterials.materialSamples = 200;
  return r;
}

ImageF ball() {
  return test::makeVolume(test::makeGeometry(32, 32, 32), [](std::size_t i, std::size_t j, std::size_t k) {
    return std::hypot(double(i) - 16, double(j) - 16, double(k) - 16) < 10 ? 100.f : 0.f;
  });
}

/// The exact visibility of the sphere from (12, 12, 8) above slab(6): a direction is blocked
/// when it meets the floor's top (opacity reaches 1 at z = 5.45 under opaqueAbove50) inside the
/// box's x, y extents; a ray that leaves through a side sees the environment.
double openFrom(const glm::dvec3& w) {
  const glm::dvec3 p(12, 12, 8);
  if (w.z >= 0) return 1.0;
  const double t = (5.45 - p.z) / w.z;
  const glm::dvec3 hit = p + t * w;
  return hit.x >= 0 && hit.x <= 23 && hit.y >= 0 && hit.y <= 23 ? 0.0 : 1.0;
}

bool has(const std::vector<std::string>& built, const std::string& name) { return std::find(built.begin(), built.end(), name) != built.end(); }
} // namespace

TEST(ShMaterials, An_empty_volume_leaves_every_point_unoccluded_exactly_the_DC_of_a_constant_1) {
  const ImageF v = slab(-1);
  ShMaterialsSettings s;
  s.samples = 50;
  const ShmCoefficients c = project(v, opaqueAbove50(glm::dvec3(1)), s);
  for (int k = 0; k < c.size[2]; ++k) {
    const float* p = at(c, c.size[0] / 2, c.size[1] / 2, k);
    EXPECT_NEAR(p[0], 2.0 * std::sqrt(kPi), 1e-4);
    EXPECT_NEAR(p[2], 0.0, 0.05); // Y_10: the Fibonacci lattice is symmetric in z up to its quadrature error
  }
}

TEST(ShMaterials, A_point_above_an_opaque_floor_sees_the_geometric_visibility_as_its_SH_coefficients) {
  // The expected coefficients: the geometric visibility (openFrom) projected by fine strata.
  const sh::Coefficients expected = sh::projectStratified(openFrom, 300, 600);
  const ImageF v = slab(6);
  ShMaterialsSettings s;
  s.samples = 400;
  s.resolutionScale = 1;
  s.rayLengthMm = 60;
  const ShmCoefficients c = project(v, opaqueAbove50(glm::dvec3(1)), s);
  const float* p = at(c, 12, 12, 8); // two voxels above the floor's surface at z = 6
  EXPECT_GT(expected[0], std::sqrt(kPi)); // more than the upper hemisphere: grazing rays leave by the sides
  EXPECT_NEAR(p[0], expected[0], 0.04 * expected[0]);
  EXPECT_NEAR(p[2], expected[2], 0.04 * expected[2]);
}

TEST(ShMaterials, Colour_bleeding_carries_a_red_floors_colour_into_the_red_channel_only) {
  // Under a uniform probe of radiance 1, the fraction reaching a point above a red floor is
  // the open fraction in blue and green, and that plus the blocked fraction times 0.95 or more
  // (the floor's red, composited to the rays' 95 % termination) in red.
  const double open = sh::projectStratified(openFrom, 300, 600)[0] / (2 * std::sqrt(kPi));
  const ImageF v = slab(6);
  ShMaterialsSettings s;
  s.samples = 400;
  s.resolutionScale = 1;
  s.rayLengthMm = 60;
  s.bleeding = true;
  const ShmCoefficients c = project(v, opaqueAbove50(glm::dvec3(1, 0, 0)), s);
  std::array<std::array<float, 16>, 3> uniform{};
  for (auto& channel : uniform) channel[0] = float(2 * std::sqrt(kPi)); // radiance 1 everywhere
  const glm::vec3 e = c.integrate(glm::vec3(12, 12, 8), uniform) / float(4 * kPi);
  EXPECT_NEAR(e.b, open, 0.03);
  EXPECT_NEAR(e.g, open, 0.03);
  EXPECT_GT(e.r, open + (1 - open) * 0.95 - 0.03);
  EXPECT_LT(e.r, 1.02);
  // Luminance in 16, each chroma volume in 4 coefficients: 24 floats per point instead of 3 x 16.
  EXPECT_EQ(c.bytes() * 2, c.uncompressedBytes());
}

TEST(ShMaterials, Skin_scattering_keeps_uniform_light_and_softens_a_shadow_edge_more_in_red_than_in_blue) {
  ShmCoefficients lmi;
  lmi.size = {21, 3, 3};
  lmi.spacingMm = glm::dvec3(0.5);
  lmi.luma = 4;
  lmi.chroma = 1;
  lmi.values.assign(lmi.points() * std::size_t(lmi.stride()), 0.f);
  lmi.near.assign(lmi.points(), 1);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 21; ++i) const_cast<float*>(at(lmi, i, j, k))[0] = i < 10 ? 0.f : kUnoccludedDc; // dark left, lit right, white
  TransferFunction tf;
  tf.materials = {TransferFunction::Material{0, 1, "lambert", {}, "skin1"}};
  const std::vector<ProjectedMaterial> skin = projectMaterials(tf, 100);
  const ShmCoefficients out = scatterCoefficients(lmi, skin, {}, 3.0);
  std::array<std::array<float, 16>, 3> uniform{};
  for (auto& channel : uniform) channel[0] = float(2 * std::sqrt(kPi));
  const glm::vec3 dark = out.integrate(glm::vec3(8, 1, 1), uniform) / float(4 * kPi), lit = out.integrate(glm::vec3(20, 1, 1), uniform) / float(4 * kPi);
  EXPECT_GT(dark.r, 2 * dark.b) << "red light travels further into the shadow";
  EXPECT_GT(dark.r, 0.02f);
  EXPECT_NEAR(lit.b, 1.0, 0.05);
  // Uniform light stays uniform: the weights sum to 1 per channel.
  for (float& x : lmi.values) x = 0.f;
  for (std::size_t n = 0; n < lmi.points(); ++n) lmi.values[n * std::size_t(lmi.stride())] = kUnoccludedDc;
  const ShmCoefficients flat = scatterCoefficients(lmi, skin, {}, 3.0);
  for (std::size_t n = 0; n < flat.values.size(); ++n) EXPECT_NEAR(flat.values[n], lmi.values[n], 1e-4);
}

TEST(ShMaterials, A_ball_lit_by_the_disk_probe_is_brighter_toward_the_light_and_the_sky_probe_lights_its_top) {
  const ImageF v = ball();
  RenderRequest r = ballRequest(v);
  r.camera = Camera::orbit(glm::dvec3(16), 120, 0, 0);
  r.lights = {RenderLight{}};
  r.lights[0].fixedInWorld = true;
  r.lights[0].worldToLight = glm::dvec3(0, 0, 1); // from above (superior)
  r.phong.ambient = 0.1;
  EffectGraph graph;
  const RenderResult lit = renderVolume(r, graph);
  // The image's rows: find the ball's top and bottom rows through the centre column.
  auto luminance = [&](const RenderResult& res, int y) { const glm::vec4 c = res.color[res.index(12, y)]; return c.r + c.g + c.b; };
  int top = -1, bottom = -1;
  for (int y = 0; y < 24; ++y)
    if (lit.color[lit.index(12, y)].a > 0.5f) {
      if (top < 0) top = y;
      bottom = y;
    }
  ASSERT_GE(top, 0);
  ASSERT_GT(bottom, top + 4);
  // The camera's image rows run down from the superior side, whichever: compare the two ends.
  const float a = luminance(lit, top + 1), b = luminance(lit, bottom - 1);
  EXPECT_GT(std::max(a, b), 2 * std::min(a, b)) << "one end faces the light";
  r.shMaterials.probe = 1; // sky: bright above, brown ground below
  const RenderResult sky = renderVolume(r, graph);
  EXPECT_TRUE(has(sky.built, "shm-probe"));
  EXPECT_FALSE(has(sky.built, "shm-lmi")) << "a probe change rebuilds no coefficient volume";
  const float sa = luminance(sky, top + 1), sb = luminance(sky, bottom - 1);
  EXPECT_EQ(a > b, sa > sb) << "the sky lights the same end the overhead disk light did";
}

TEST(ShMaterials, Turning_the_probe_or_the_light_rebuilds_nothing) {
  const ImageF v = ball();
  RenderRequest r = ballRequest(v);
  r.shMaterials.probe = 2;
  EffectGraph graph;
  const RenderResult first = renderVolume(r, graph);
  EXPECT_TRUE(has(first.built, "shm-lmi"));
  EXPECT_TRUE(has(first.built, "shm-materials"));
  for (double deg : {30.0, 90.0, 200.0}) {
    r.shMaterials.probeRotationDeg = deg;
    r.camera = Camera::orbit(glm::dvec3(16), 120, deg, 15);
    EXPECT_TRUE(renderVolume(r, graph).built.empty()) << deg;
  }
  r.shMaterials.probe = 0;
  for (double az : {0.0, 40.0, 80.0}) {
    r.lights[0].azimuthDeg = az;
    EXPECT_TRUE(renderVolume(r, graph).built.empty()) << az;
  }
  EXPECT_EQ(graph.builds("shm-lmi"), 1);
}

TEST(ShMaterials, A_material_change_rebuilds_only_what_reads_M_and_a_TF_change_rebuilds_the_coefficient_volumes) {
  const ImageF v = ball();
  RenderRequest r = ballRequest(v);
  r.shMaterials.scattering = true;
  r.transferFunction.materials = {TransferFunction::Material{0, 100, "lambert", {}, "skin1"}};
  EffectGraph graph;
  const RenderResult first = renderVolume(r, graph);
  EXPECT_TRUE(has(first.built, "shm-lmi"));
  EXPECT_TRUE(has(first.built, "shm-scattering"));
  EXPECT_FALSE(has(first.built, "shm-material-index")) << "one material: nothing to look up per point";
  const EffectGraph::Counters before = graph.counters();
  r.transferFunction.materials[0].medium = "marble";
  const RenderResult changed = renderVolume(r, graph);
  EXPECT_EQ(changed.built, (std::vector<std::string>{"shm-materials", "shm-scattering"}));
  EXPECT_EQ(graph.counters().tableBuilds, before.tableBuilds);
  EXPECT_EQ(graph.builds("shm-lmi"), 1);
  r.transferFunction.opacity[2].alpha = 0.6;
  const RenderResult tf = renderVolume(r, graph);
  EXPECT_TRUE(has(tf.built, "shm-lmi"));
  EXPECT_TRUE(has(tf.built, "shm-scattering"));
  EXPECT_FALSE(has(tf.built, "shm-materials")) << "the materials did not change";
}

TEST(ShMaterials, Scattering_off_runs_no_scattering_pass_and_two_materials_build_the_material_index) {
  const ImageF v = ball();
  RenderRequest r = ballRequest(v);
  EffectGraph graph;
  const RenderResult off = renderVolume(r, graph);
  EXPECT_FALSE(has(off.built, "shm-scattering"));
  EXPECT_FALSE(has(off.built, "shm-material-index"));
  EXPECT_EQ(graph.builds("shm-scattering"), 0);
  r.shMaterials.scattering = true;
  r.transferFunction.materials = {TransferFunction::Material{0, 60, "lambert", {}, "skin1"},
                                  TransferFunction::Material{60, 100, "phong", {{"exponent", 20}}, ""}};
  const RenderResult on = renderVolume(r, graph);
  EXPECT_TRUE(has(on.built, "shm-material-index"));
  EXPECT_TRUE(has(on.built, "shm-scattering"));
  EXPECT_FALSE(has(on.built, "shm-lmi"));
}
