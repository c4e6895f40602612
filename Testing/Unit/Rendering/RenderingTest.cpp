// The ray caster against closed forms: the transmittance of homogeneous slabs, opacity near
// 1, hand-computed interpolation, and hard geometric cases that must not make NaN.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/RayBox.h"
#include "Rendering/VolumeRenderer.h"
#include "Rendering/VolumeSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace tv;

namespace {

TransferFunction constantTf(double alpha) {
  TransferFunction tf;
  tf.color = {{0.0, glm::dvec3(1.0)}, {1.0, glm::dvec3(1.0)}};
  tf.opacity = {{-1.0, alpha}, {2.0, alpha}};
  return tf;
}

/// A camera on the z axis of the volume looking along +z, so the centre ray crosses the
/// whole slab [0, n-1] along k.
Camera axisCamera(const Geometry& g) {
  Camera c;
  const glm::dvec3 center = g.centre();
  c.target = center;
  c.eye = center - glm::dvec3(0, 0, 200);
  c.up = glm::dvec3(0, 1, 0);
  c.verticalFieldOfViewDeg = 1.0;
  return c;
}

RenderRequest slabRequest(const ImageF& volume, double alpha, double step) {
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction = constantTf(alpha);
  r.camera = axisCamera(volume.geometry);
  r.model = IlluminationModel::None;
  r.rayCast.stepMm = step;
  r.rayCast.earlyTerminationOpacity = 1.0;
  r.width = r.height = 1;
  return r;
}

bool allFinite(const RenderResult& r) {
  for (std::size_t n = 0; n < r.color.size(); ++n) {
    const glm::vec4 c = r.color[n];
    if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) return false;
    if (std::isnan(r.depth[n])) return false;
  }
  return true;
}

} // namespace

TEST(Rendering, A_homogeneous_slab_gives_the_analytic_transmittance_for_steps_from_0_01_to_2_mm) {
  // 10.5 mm of material along the ray: k from 0 to 7 at 1.5 mm.
  const ImageF slab(test::makeGeometry(3, 3, 8, {1, 1, 1.5}), 0.5f);
  const double alpha = 0.3, length = 7 * 1.5;
  for (double step : {0.01, 0.03, 0.1, 0.37, 1.0, 2.0}) {
    EffectGraph graph;
    const RenderResult r = renderVolume(slabRequest(slab, alpha, step), graph);
    const double transmittance = 1.0 - r.color[0].a;
    EXPECT_NEAR(transmittance, std::pow(1.0 - alpha, length), 1e-5) << "step " << step;
  }
}

TEST(Rendering, Opacity_correction_stays_exact_as_opacity_goes_to_1_and_steps_to_0) {
  for (double alpha : {0.5, 0.999, 0.9999999})
    for (double step : {1e-4, 0.01, 0.5, 2.0}) {
      const long double exact = 1.0L - std::pow(1.0L - (long double)(float)alpha, (long double)(float)step);
      EXPECT_NEAR(correctedOpacity(float(alpha), float(step)) / double(exact), 1.0, 1e-6) << alpha << " " << step;
    }
  EXPECT_EQ(correctedOpacity(1.0f, 0.01f), 1.0f);
  EXPECT_EQ(correctedOpacity(0.0f, 0.01f), 0.0f);
  // Through the whole caster: a slab of opacity 0.9999999 per mm is opaque to 1e-6.
  const ImageF slab(test::makeGeometry(3, 3, 5), 0.5f);
  EffectGraph graph;
  const RenderResult r = renderVolume(slabRequest(slab, 0.9999999, 0.05), graph);
  EXPECT_NEAR(r.color[0].a, 1.0, 1e-6);
}

TEST(Rendering, Nearest_and_trilinear_match_hand_computed_values_on_two_voxels) {
  ImageF two(test::makeGeometry(2, 1, 1), 0.f);
  two.at(0, 0, 0) = 2.f;
  two.at(1, 0, 0) = 10.f;
  const VolumeSampler<float> s(two);
  EXPECT_FLOAT_EQ(s.trilinear({0.25f, 0, 0}), 4.f);
  EXPECT_FLOAT_EQ(s.trilinear({0.75f, 0, 0}), 8.f);
  EXPECT_FLOAT_EQ(s.nearest({0.25f, 0, 0}), 2.f);
  EXPECT_FLOAT_EQ(s.nearest({0.75f, 0, 0}), 10.f);
  EXPECT_FLOAT_EQ(s.trilinear({-3.f, 0, 0}), 2.f); // clamped
  Image<std::uint8_t> bytes(test::makeGeometry(2, 1, 1), 0);
  bytes.at(1, 0, 0) = 200;
  EXPECT_FLOAT_EQ(VolumeSampler<std::uint8_t>(bytes).trilinear({0.5f, 0, 0}), 100.f);
}

TEST(Rendering, Rays_parallel_to_faces_grazing_edges_and_corners_are_handled) {
  const glm::dvec3 lo(0.0), hi(4.0);
  EXPECT_TRUE(intersectBox({2, 2, -5}, {0, 0, 1}, lo, hi).exit == 9.0);
  EXPECT_FALSE(intersectBox({2, 2, -5}, {0, 0, 1}, lo, hi).empty());
  EXPECT_FALSE(intersectBox({4, 4, -5}, {0, 0, 1}, lo, hi).empty()); // along an edge
  EXPECT_TRUE(intersectBox({4.001, 2, -5}, {0, 0, 1}, lo, hi).empty());
  const RaySpan corner = intersectBox({-1, -1, -1}, glm::normalize(glm::dvec3(1, 1, 1)), lo, hi);
  EXPECT_NEAR(corner.enter, std::sqrt(3.0), 1e-12);
  const RaySpan inside = intersectBox({1, 1, 1}, {1, 0, 0}, lo, hi);
  EXPECT_EQ(inside.enter, 0.0);
  EXPECT_EQ(inside.exit, 3.0);
}

TEST(Rendering, No_NaN_with_zero_gradients_grazing_rays_a_camera_inside_and_an_empty_volume) {
  const Geometry g = test::makeGeometry(16, 16, 16, {1, 1, 1}, {0, 0, 0});
  const ImageF constant(g, 0.5f), empty(g, 0.f);
  EffectGraph graph;
  RenderRequest r = slabRequest(constant, 0.2, 0.5);
  r.model = IlluminationModel::Phong; // every gradient is zero
  r.width = r.height = 24;
  r.camera.verticalFieldOfViewDeg = 20;
  EXPECT_TRUE(allFinite(renderVolume(r, graph)));
  // Grazing: the eye on the plane of a face and on the line of an edge.
  r.camera.eye = glm::dvec3(0, 15, -50);
  r.camera.target = glm::dvec3(0, 15, 50);
  EXPECT_TRUE(allFinite(renderVolume(r, graph)));
  r.camera.eye = glm::dvec3(-10, -10, -10);
  r.camera.target = glm::dvec3(15, 15, 15);
  EXPECT_TRUE(allFinite(renderVolume(r, graph)));
  // Inside the volume.
  r.camera.eye = glm::dvec3(7.5, 7.5, 7.5);
  r.camera.target = glm::dvec3(7.5, 7.5, 30);
  const RenderResult inside = renderVolume(r, graph);
  EXPECT_TRUE(allFinite(inside));
  EXPECT_GT(inside.color[inside.index(12, 12)].a, 0.5f); // 7.5 mm of 0.2/mm ahead
  r.volume = &empty;
  r.transferFunction.opacity = {{0.0, 0.0}, {0.25, 0.0}, {0.5, 0.2}}; // nothing visible at 0
  r.screenSpace.ssao = r.screenSpace.depthDarkening = r.screenSpace.contours = true;
  const RenderResult nothing = renderVolume(r, graph);
  EXPECT_TRUE(allFinite(nothing));
  for (const auto& c : nothing.color) EXPECT_EQ(c.a, 0.f);
}

TEST(Rendering, One_and_two_threads_give_bitwise_identical_images) {
  const Geometry g = test::makeGeometry(40, 36, 32, {1.0, 1.1, 1.3}, {0, 0, 0}, test::rotation(15, {0, 0, 1}));
  const ImageF ball = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const double r = std::sqrt(std::pow(i - 20.0, 2) + std::pow(j - 18.0, 2) + std::pow(k - 16.0, 2));
    return float(std::clamp(14.0 - r, 0.0, 10.0) * 10.0 + (i % 3));
  });
  RenderRequest r;
  r.volume = &ball;
  r.transferFunction.color = {{0, glm::dvec3(0.2, 0.4, 0.8)}, {100, glm::dvec3(1.0, 0.9, 0.7)}};
  r.transferFunction.opacity = {{0, 0.0}, {20, 0.0}, {60, 0.3}, {100, 0.9}};
  r.camera = Camera::orbit(glm::dvec3(20, 20, 20), 150, 30, 20);
  r.width = r.height = 64;
  r.screenSpace.ssao = r.screenSpace.contours = true;
  EffectGraph a, b;
  r.threads = 1;
  const RenderResult one = renderVolume(r, a);
  r.threads = 2;
  const RenderResult two = renderVolume(r, b);
  ASSERT_EQ(one.color.size(), two.color.size());
  EXPECT_EQ(0, std::memcmp(one.color.data(), two.color.data(), one.color.size() * sizeof(glm::vec4)));
  EXPECT_EQ(0, std::memcmp(one.depth.data(), two.depth.data(), one.depth.size() * sizeof(float)));
  EXPECT_EQ(one.samples, two.samples);
}

TEST(Rendering, Empty_space_skipping_changes_nothing_but_the_sample_count) {
  const Geometry g = test::makeGeometry(64, 64, 64);
  const ImageF sparse = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return (i > 40 && i < 50 && j > 20 && j < 30 && k > 10 && k < 50) ? 100.f : 0.f;
  });
  RenderRequest r;
  r.volume = &sparse;
  r.transferFunction = constantTf(0.0);
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 0.5}};
  r.camera = Camera::orbit(glm::dvec3(32), 200, 20, 10);
  r.width = r.height = 48;
  EffectGraph graph;
  r.rayCast.emptySpaceSkipping = false;
  const RenderResult full = renderVolume(r, graph);
  r.rayCast.emptySpaceSkipping = true;
  const RenderResult skipped = renderVolume(r, graph);
  EXPECT_LT(skipped.samples * 3, full.samples);
  for (std::size_t n = 0; n < full.color.size(); ++n) EXPECT_EQ(full.color[n], skipped.color[n]) << n;
}

TEST(Rendering, Bad_requests_are_refused) {
  const ImageF v(test::makeGeometry(4, 4, 4), 1.f);
  RenderRequest r = slabRequest(v, 0.5, 0.5);
  EffectGraph graph;
  r.rayCast.stepMm = 0.0;
  EXPECT_THROW(renderVolume(r, graph), InputError);
  r.rayCast.stepMm = 0.5;
  r.width = 0;
  EXPECT_THROW(renderVolume(r, graph), InputError);
  r.width = 1;
  r.volume = static_cast<const ImageF*>(nullptr);
  EXPECT_THROW(renderVolume(r, graph), InputError);
}

TEST(Rendering, Integer_volumes_render_exactly_like_their_float_copies) {
  const Geometry g = test::makeGeometry(24, 20, 18, {1, 1.2, 1.5});
  Image<std::uint8_t> bytes(g, 0);
  Image<std::int16_t> shorts(g, 0);
  ImageF floats(g, 0.f);
  for (std::size_t n = 0; n < bytes.voxels.size(); ++n) {
    const int v = int((n * 2654435761u) % 7 == 0 ? 200 : (n % 23) * 3);
    bytes.voxels[n] = std::uint8_t(v);
    shorts.voxels[n] = std::int16_t(v - 100);
    floats.voxels[n] = float(v);
  }
  RenderRequest r;
  r.transferFunction.color = {{0, glm::dvec3(0.1, 0.3, 0.9)}, {200, glm::dvec3(1.0, 0.8, 0.2)}};
  r.transferFunction.opacity = {{0, 0.0}, {30, 0.0}, {200, 0.7}};
  r.camera = Camera::orbit(glm::dvec3(12, 12, 12), 90, 40, 20);
  r.width = r.height = 32;
  EffectGraph a, b, c;
  r.volume = &floats;
  const RenderResult fromFloat = renderVolume(r, a);
  r.volume = &bytes;
  const RenderResult fromBytes = renderVolume(r, b);
  EXPECT_EQ(fromFloat.color, fromBytes.color);
  // Signed voxels shifted by -100 with the TF shifted alike give the same image too.
  for (auto& p : r.transferFunction.color) p.x -= 100;
  for (auto& p : r.transferFunction.opacity) p.x -= 100;
  r.volume = &shorts;
  const RenderResult fromShorts = renderVolume(r, c);
  double worst = 0;
  for (std::size_t n = 0; n < fromFloat.color.size(); ++n)
    worst = std::max(worst, double(glm::length(fromFloat.color[n] - fromShorts.color[n])));
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(fromFloat.samples, 0u);
}
