// The brute-force reference (Rendering/Reference) against closed forms: what it computes is
// the truth the models are measured against, so it is checked on scenes with known answers.
#include "Fixtures/TestFixtures.h"

#include "Rendering/Reference/AnalyticScenes.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/Reference/ReferenceRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;
using namespace tv::reference;

namespace {

/// Material (opacity 1 per mm) below k = 16 of a 40^3 box, air above.
ImageF halfSpace() {
  return test::makeVolume(test::makeGeometry(40, 40, 40), [](std::size_t, std::size_t, std::size_t k) { return k < 16 ? 100.f : 0.f; });
}

RenderRequest opaqueRequest(const ImageF& v, IlluminationModel model) {
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.color = {{0, glm::dvec3(1.0)}, {100, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 1.0}};
  r.model = model;
  r.camera = Camera::orbit(glm::dvec3(19.5), 150, 0, 0);
  return r;
}

} // namespace

TEST(Reference, Ambient_occlusion_above_an_opaque_plane_is_one_minus_half_the_solid_angle_the_plane_blocks) {
  // At height d above an opaque plane, a ray of length R hits the plane when its angle below
  // the horizon has sin > d / R: a fraction (1 - d / R) / 2 of the sphere. The plane is the
  // voxels below k = 16 with trilinear edges: the TF's opacity ramp (values 50..100) lies at
  // k = 15 ... 15.5, so heights are measured from 15.25 +- 0.25.
  const ImageF v = halfSpace();
  RenderRequest r = opaqueRequest(v, IlluminationModel::AmbientOcclusion);
  r.ambientOcclusion.radiusMm = 8;
  ReferenceSettings s;
  s.directions = 2048;
  for (double d : {1.0, 3.0, 6.0}) {
    const double expected = 1.0 - 0.5 * (1.0 - d / 8.0);
    const double got = referenceLight(r, glm::dvec3(19.5, 19.5, 15.25 + d), s);
    EXPECT_NEAR(got, expected, 0.5 * 0.25 / 8.0 + 0.01) << d; // the edge's quarter voxel + MC
  }
  // Far above (beyond the radius) nothing occludes.
  EXPECT_NEAR(referenceLight(r, glm::dvec3(19.5, 19.5, 30), s), 1.0, 1e-6);
}

TEST(Reference, Light_through_a_uniform_fog_is_attenuated_as_Beer_Lambert_says) {
  // A box of uniform opacity 0.1 per mm: the light ray from the centre toward +z leaves
  // after 19.5 mm (to the last voxel centre), so the transmittance is 0.9^19.5.
  const ImageF v = test::makeVolume(test::makeGeometry(40, 40, 40), [](std::size_t, std::size_t, std::size_t) { return 100.f; });
  RenderRequest r = opaqueRequest(v, IlluminationModel::ShadowVolume);
  r.transferFunction.opacity = {{0, 0.1}, {100, 0.1}};
  r.lights = {RenderLight{}};
  r.lights[0].fixedInWorld = true;
  r.lights[0].worldToLight = glm::dvec3(0, 0, 1);
  EXPECT_NEAR(referenceLight(r, glm::dvec3(19.5, 19.5, 19.5)), std::pow(0.9, 19.5), 1e-4);
  // And the sphere visibility of the fog within 8 mm: every direction alike, 0.9^8.
  r.model = IlluminationModel::AmbientOcclusion;
  r.ambientOcclusion.radiusMm = 8;
  EXPECT_NEAR(referenceLight(r, glm::dvec3(19.5, 19.5, 19.5)), std::pow(0.9, 8.0), 1e-4);
}

TEST(Reference, Cone_visibility_above_a_plane_is_one_for_a_cone_that_points_away_and_zero_into_it) {
  const ImageF v = halfSpace();
  RenderRequest r = opaqueRequest(v, IlluminationModel::MultidirectionalOcclusion);
  // Camera looking down -z from above: the directional-occlusion cone points up (+z), away.
  r.camera = Camera{glm::dvec3(19.5, 19.5, 200), glm::dvec3(19.5, 19.5, 19.5), glm::dvec3(0, 1, 0)};
  r.model = IlluminationModel::DirectionalOcclusion;
  EXPECT_NEAR(referenceLight(r, glm::dvec3(19.5, 19.5, 17)), 1.0, 1e-6);
  // Camera below, looking up: the cone toward the camera points down, into the material.
  r.camera = Camera{glm::dvec3(19.5, 19.5, -200), glm::dvec3(19.5, 19.5, 19.5), glm::dvec3(0, 1, 0)};
  EXPECT_LT(referenceLight(r, glm::dvec3(19.5, 19.5, 17)), 1e-4);
}

TEST(Reference, Its_images_converge_and_are_the_same_for_any_thread_order) {
  const AnalyticScene ball = smoothBall();
  RenderRequest r = ball.request();
  r.width = r.height = 24;
  r.model = IlluminationModel::AmbientOcclusion;
  ReferenceSettings s;
  s.directions = 32;
  const RenderResult a = renderReference(r, s), b = renderReference(r, s);
  EXPECT_EQ(rmse(a, b), 0.0);
  // Monte Carlo: the difference between N and 4N directions shrinks as N grows.
  const double coarse = convergedReference(r, s).differenceRmse;
  s.directions = 128;
  const double fine = convergedReference(r, s).differenceRmse;
  EXPECT_GT(coarse, 0.0);
  EXPECT_LT(fine, 0.75 * coarse);
}

TEST(Reference, Its_noise_estimate_predicts_its_error_against_a_much_finer_reference) {
  // Two independent halves: the estimate RMSE(A, B) / 2 is the mean's own noise. Checked
  // against the error actually left (against 32x the directions, whose own noise is sqrt(32)
  // smaller): within a factor 1.5 either way (the estimate from 24^2 pixels is itself noisy).
  const AnalyticScene slab = slabWithPit();
  RenderRequest r = slab.request();
  r.width = r.height = 24;
  r.model = IlluminationModel::AmbientOcclusion;
  ReferenceSettings s;
  s.directions = 8;
  s.viewStepMm = s.visibilityStepMm = 0.5;
  const ConvergenceEstimate coarse = convergedReference(r, s);
  EXPECT_EQ(coarse.directions, 16);
  s.directions = 256;
  s.seed = 99;
  const ConvergenceEstimate fine = convergedReference(r, s);
  const double actual = rmse(coarse.image, fine.image);
  EXPECT_GT(coarse.noiseRmse, actual / 1.5);
  EXPECT_LT(coarse.noiseRmse, actual * 1.5);
  // With a target, directions double until the estimate meets it.
  s.directions = 8;
  s.targetNoise = 0.5 * coarse.noiseRmse;
  const ConvergenceEstimate targeted = convergedReference(r, s);
  EXPECT_LE(targeted.noiseRmse, s.targetNoise);
  EXPECT_GT(targeted.directions, 16);
  // A light ray to the box has no random directions: one image, no noise, the same image.
  r.model = IlluminationModel::ShadowVolume;
  const ConvergenceEstimate ray = convergedReference(r, s);
  EXPECT_EQ(ray.directions, 0);
  EXPECT_EQ(rmse(ray.image, renderReference(r, s)), 0.0);
}
