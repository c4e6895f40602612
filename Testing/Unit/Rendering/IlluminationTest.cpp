// Illumination models on an opaque ball above an opaque floor, with and without the ball.
#include "Fixtures/CountingCancel.h"
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"

#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/ShadowVolume/LightVolume.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/Descriptor.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace tv;

namespace {

ImageF ballAboveFloor(bool withBall) {
  const Geometry g = test::makeGeometry(64, 64, 48, {1, 1, 1});
  return test::makeVolume(g, [withBall](std::size_t i, std::size_t j, std::size_t k) {
    if (k < 6) return 100.f;                                                                       // floor
    if (withBall && std::hypot(double(i) - 32, double(j) - 32, double(k) - 28) < 9) return 100.f;  // ball
    return 0.f;
  });
}

/// Pixel of a world point in the request's image.
glm::ivec2 project(const RenderRequest& r, const glm::dvec3& p) {
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const glm::dvec3 d = p - rays.eye;
  const double z = glm::dot(d, rays.forward);
  const double u = glm::dot(d, rays.right) / z / (rays.tanHalf * rays.aspect), v = glm::dot(d, rays.up) / z / rays.tanHalf;
  return glm::ivec2(int((u + 1) * 0.5 * r.width), int((1 - v) * 0.5 * r.height));
}

RenderRequest scene(const ImageF& v, IlluminationModel model, double cameraElevation = 45) {
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.color = {{0, glm::dvec3(0.8)}, {100, glm::dvec3(0.8)}};
  r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 1.0}};
  r.model = model;
  // Light from above and +x; the shadow falls toward -x on the floor; the camera looks from
  // -x and above, so the shadowed floor is in view.
  RenderLight light;
  light.fixedInWorld = true;
  light.worldToLight = glm::normalize(glm::dvec3(1, 0, 1.2));
  r.lights = {light};
  r.camera = Camera::orbit(glm::dvec3(32, 32, 10), 160, -90, cameraElevation);
  r.width = r.height = 96;
  r.shadowVolume.coneSamples = 1;
  return r;
}

float floorBrightness(IlluminationModel model, bool withBall, const glm::dvec3& floorPoint, double cameraElevation = 45) {
  const ImageF v = ballAboveFloor(withBall);
  const RenderRequest r = scene(v, model, cameraElevation);
  EffectGraph graph;
  const RenderResult image = renderVolume(r, graph);
  const glm::ivec2 p = project(r, floorPoint);
  const glm::vec4 c = image.color[image.index(p.x, p.y)];
  return (c.r + c.g + c.b) / 3.f;
}

} // namespace

TEST(Illumination, Shadow_volume_darkens_the_floor_under_the_ball_and_Blinn_Phong_does_not) {
  // Where the ray from the ball centre toward -light meets the floor top (k = 5.5).
  const glm::dvec3 toLight = glm::normalize(glm::dvec3(1, 0, 1.2));
  const glm::dvec3 centre(32, 32, 28);
  const glm::dvec3 shadow = centre - toLight * ((centre.z - 5.5) / toLight.z);
  const float litShadowVolume = floorBrightness(IlluminationModel::ShadowVolume, false, shadow);
  const float shadedShadowVolume = floorBrightness(IlluminationModel::ShadowVolume, true, shadow);
  EXPECT_LT(shadedShadowVolume, 0.6f * litShadowVolume);
  const float litPhong = floorBrightness(IlluminationModel::Phong, false, shadow);
  const float phongWithBall = floorBrightness(IlluminationModel::Phong, true, shadow);
  EXPECT_NEAR(phongWithBall, litPhong, 0.01f * litPhong);
  // Far from the shadow the floor is as bright with the ball as without.
  const glm::dvec3 away(50, 10, 5.5);
  EXPECT_NEAR(floorBrightness(IlluminationModel::ShadowVolume, true, away),
              floorBrightness(IlluminationModel::ShadowVolume, false, away), 0.02f);
}

const glm::dvec3 kToLight = glm::normalize(glm::dvec3(1, 0, 1.2));
const glm::dvec3 kBallCentre(32, 32, 28);

/// Where the ray from the ball centre away from the light meets the floor top (k = 5.5).
glm::dvec3 shadowCentre() { return kBallCentre - kToLight * ((kBallCentre.z - 5.5) / kToLight.z); }

TEST(Illumination, Half_angle_slicing_and_multidirectional_occlusion_darken_the_floor_under_the_ball) {
  // Camera elevation 60: the light is 68 degrees from the viewer, inside the hemisphere
  // multidirectional occlusion lights (no clamping moves the shadow).
  for (IlluminationModel model : {IlluminationModel::HalfAngle, IlluminationModel::MultidirectionalOcclusion}) {
    const float lit = floorBrightness(model, false, shadowCentre(), 60);
    const float shadowed = floorBrightness(model, true, shadowCentre(), 60);
    EXPECT_LT(shadowed, 0.6f * lit) << int(model);
    const glm::dvec3 away(50, 10, 5.5);
    EXPECT_NEAR(floorBrightness(model, true, away, 60), floorBrightness(model, false, away, 60), 0.03f) << int(model);
  }
}

TEST(Illumination, Directional_occlusion_darkens_the_floor_around_the_ball_toward_the_camera) {
  const ImageF v = ballAboveFloor(true);
  const RenderRequest r = scene(v, IlluminationModel::DirectionalOcclusion);
  // The floor point seen just past the ball's side silhouette: the ray passes 2 mm beside
  // the ball, which lies inside that point's occlusion cone toward the camera.
  const glm::dvec3 eye = r.camera.eye;
  const glm::dvec3 grazing = kBallCentre + r.camera.right() * 11.0;
  const glm::dvec3 direction = glm::normalize(grazing - eye);
  const glm::dvec3 behind = eye + direction * ((5.5 - eye.z) / direction.z);
  const float with = floorBrightness(IlluminationModel::DirectionalOcclusion, true, behind);
  const float without = floorBrightness(IlluminationModel::DirectionalOcclusion, false, behind);
  EXPECT_LT(with, 0.85f * without) << with << " " << without;
  const glm::dvec3 away(50, 10, 5.5);
  EXPECT_NEAR(floorBrightness(IlluminationModel::DirectionalOcclusion, true, away),
              floorBrightness(IlluminationModel::DirectionalOcclusion, false, away), 0.03f);
}

TEST(Illumination, Spherical_harmonic_lighting_darkens_the_floor_under_the_ball_softly) {
  const float lit = floorBrightness(IlluminationModel::SphericalHarmonics, false, shadowCentre());
  const float shadowed = floorBrightness(IlluminationModel::SphericalHarmonics, true, shadowCentre());
  EXPECT_LT(shadowed, 0.85f * lit);
  // Soft: 12 mm from the centre, 3 mm beyond the geometric edge of the ball's shadow, the
  // floor is still darker than unshadowed, where the hard shadow volume is back to full light.
  const glm::dvec3 beyond = shadowCentre() + glm::dvec3(0, 12, 0);
  EXPECT_LT(floorBrightness(IlluminationModel::SphericalHarmonics, true, beyond), 0.95f * lit);
  EXPECT_NEAR(floorBrightness(IlluminationModel::ShadowVolume, true, beyond), floorBrightness(IlluminationModel::ShadowVolume, false, beyond),
              0.02f);
  const glm::dvec3 away(50, 10, 5.5);
  EXPECT_NEAR(floorBrightness(IlluminationModel::SphericalHarmonics, true, away),
              floorBrightness(IlluminationModel::SphericalHarmonics, false, away), 0.03f);
}

TEST(Illumination, Rotating_the_light_rotates_SH_coefficients_and_rebuilds_no_SH_volume) {
  const ImageF v = ballAboveFloor(true);
  RenderRequest r = scene(v, IlluminationModel::SphericalHarmonics);
  r.width = r.height = 32;
  EffectGraph graph;
  const RenderResult first = renderVolume(r, graph);
  r.lights[0].worldToLight = glm::normalize(glm::dvec3(-1, 0.5, 1));
  const RenderResult second = renderVolume(r, graph);
  EXPECT_EQ(graph.counters().shVolumeBuilds, 1);
  EXPECT_TRUE(second.built.empty());
  double change = 0;
  for (std::size_t n = 0; n < first.color.size(); ++n) change += std::abs(first.color[n].r - second.color[n].r);
  EXPECT_GT(change, 0.5); // the lighting did move
  r.transferFunction.opacity.back().alpha = 0.5;
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().shVolumeBuilds, 2); // a TF change rebuilds it
}

TEST(Illumination, A_cancel_stops_the_SH_volume_build_itself_not_only_the_frame_after_it) {
  // Issue 14: the SH build polled no one, so Ctrl-C waited for it (11 s on the Colin27 T1).
  const ImageF v = ballAboveFloor(true);
  RenderRequest r = scene(v, IlluminationModel::SphericalHarmonics);
  r.width = r.height = 16;
  EffectGraph graph;
  test::CancelAfter cancel;
  EXPECT_THROW(renderVolume(r, graph, cancel), Cancelled);
  EXPECT_EQ(graph.counters().shVolumeBuilds, 0);
}

TEST(Illumination, A_cancelled_light_volume_build_stops_at_the_next_slice) {
  // Issue 14, defect 8: the shadow volume's light propagation polled no one. It asks before
  // each slice (its work item, serial): asked N times it has propagated N - 1 slices.
  const ImageF v = ballAboveFloor(true);
  const TransferFunctionTable table = TransferFunctionTable::build(scene(v, IlluminationModel::ShadowVolume).transferFunction, 0, 100);
  ShadowVolumeSettings s;
  s.resolutionScale = 1.0; // 48 to 64 slices, whichever axis the light travels along
  for (int after : {0, 5}) {
    test::CountingCancel cancel(after);
    EXPECT_THROW(LightVolume::build(v, table, glm::dvec3(1, 0, 1.2), v.geometry, s, cancel), Cancelled);
    EXPECT_EQ(cancel.asked(), after + 1);
  }
  test::CountingCancel never(1000000);
  const LightVolume lv = LightVolume::build(v, table, glm::dvec3(1, 0, 1.2), v.geometry, s, never);
  EXPECT_EQ(never.asked(), lv.size[2]); // slices along z: the light comes mostly from above (+z)
}

TEST(Illumination, An_empty_scene_sees_the_whole_sphere) {
  // Nothing occludes: every SH point holds the projection of visibility 1 - band 0 is
  // 2 sqrt(pi) exactly; the rest is the quadrature error of the 64 directions.
  const ImageF v = test::makeVolume(test::makeGeometry(12, 12, 12, {2, 2, 2}), [](std::size_t, std::size_t, std::size_t) { return 0.f; });
  RenderRequest r = scene(v, IlluminationModel::SphericalHarmonics);
  EffectGraph graph;
  std::vector<std::string> built;
  const ShVolume& s = shVolumeOf(r, graph, built);
  ASSERT_EQ(s.coefficients, 16);
  for (std::size_t p = 0; p < s.values.size() / 16; ++p) {
    EXPECT_NEAR(s.values[p * 16], 2.0 * std::sqrt(3.14159265358979323846), 1e-5);
    for (int i = 1; i < 16; ++i) EXPECT_LT(std::abs(s.values[p * 16 + std::size_t(i)]), 0.05) << i; // 1.5 % of band 0
  }
  // Lit by the disk light alone, an unoccluded point receives the light's whole power.
  const auto light = shLightCoefficients(glm::normalize(glm::dvec3(1, 2, 3)), r.sphericalHarmonics, 0.0);
  EXPECT_NEAR(s.dot(glm::vec3(5, 5, 5), light.data()), 1.0, 0.05);
}

TEST(Illumination, A_red_scattering_colour_lets_red_light_into_the_shadow_volume_shadow) {
  const ImageF v = ballAboveFloor(true);
  RenderRequest r = scene(v, IlluminationModel::ShadowVolume);
  r.shadowVolume.scatteringColor = glm::dvec3(1, 0, 0); // red passes, green and blue are absorbed
  EffectGraph graph;
  const RenderResult image = renderVolume(r, graph);
  const glm::ivec2 p = project(r, shadowCentre());
  const glm::vec4 c = image.color[image.index(p.x, p.y)];
  EXPECT_GT(c.r, 2.f * c.g); // a red shadow
  const float grey = floorBrightness(IlluminationModel::ShadowVolume, true, shadowCentre());
  EXPECT_NEAR(c.g, grey, 0.02f); // green is shadowed as without scattering
}

TEST(Illumination, One_light_rotation_rebuilds_the_light_volume_but_not_the_SH_volume) {
  const ImageF v = ballAboveFloor(true);
  RenderRequest shadow = scene(v, IlluminationModel::ShadowVolume), harmonics = scene(v, IlluminationModel::SphericalHarmonics);
  shadow.width = shadow.height = harmonics.width = harmonics.height = 24;
  EffectGraph graph; // one scene, two views sharing the graph
  renderVolume(shadow, graph);
  renderVolume(harmonics, graph);
  shadow.lights[0].worldToLight = harmonics.lights[0].worldToLight = glm::normalize(glm::dvec3(0, -1, 1));
  renderVolume(shadow, graph);
  renderVolume(harmonics, graph);
  EXPECT_EQ(graph.counters().lightVolumeBuilds, 2);
  EXPECT_EQ(graph.counters().shVolumeBuilds, 1);
  EXPECT_EQ(graph.counters().gradientBuilds, 1);
}

TEST(Illumination, Every_model_builds_nothing_while_the_camera_orbits) {
  const ImageF v = ballAboveFloor(true);
  for (const ModelInfo& info : illuminationModels()) {
    RenderRequest r = scene(v, info.model);
    r.width = r.height = 24;
    EffectGraph graph;
    std::vector<std::string> first;
    for (int frame = 0; frame < 4; ++frame) {
      r.camera = Camera::orbit(glm::dvec3(32, 32, 10), 160, frame * 90.0, 30);
      const RenderResult result = renderVolume(r, graph);
      if (frame == 0) {
        first = result.built;
      } else {
        EXPECT_TRUE(result.built.empty()) << info.name << " frame " << frame;
      }
    }
    // Nothing built later means something only if the first frame built it: every shaded
    // model needs at least its normals or gradients (only the unshaded one needs nothing).
    if (info.model != IlluminationModel::None) {
      EXPECT_FALSE(first.empty()) << info.name;
    }
  }
}

TEST(Illumination, Orbiting_builds_no_light_volume_after_the_first_frame_and_a_light_rotation_rebuilds_it) {
  const ImageF v = ballAboveFloor(true);
  RenderRequest r = scene(v, IlluminationModel::ShadowVolume);
  r.width = r.height = 32;
  EffectGraph graph;
  for (int frame = 0; frame < 6; ++frame) {
    r.camera = Camera::orbit(glm::dvec3(32, 32, 10), 160, frame * 60.0, 30);
    const RenderResult result = renderVolume(r, graph);
    if (frame > 0) {
      EXPECT_TRUE(result.built.empty()) << frame;
    }
  }
  EXPECT_EQ(graph.counters().lightVolumeBuilds, 1);
  r.lights[0].worldToLight = glm::normalize(glm::dvec3(-1, 0.5, 1));
  renderVolume(r, graph);
  EXPECT_EQ(graph.counters().lightVolumeBuilds, 2);
  EXPECT_EQ(graph.counters().normalBuilds, 1); // the light does not touch the normals
}

TEST(Illumination, Light_exactly_along_an_axis_and_grazing_stays_finite_and_continuous) {
  // Exactly axis-aligned and grazing lights are where the light volume's sweep direction and
  // its slice steps degenerate. Finite is not enough (a black image is finite): each image
  // must be lit, and must be close to the one for a light a tenth of a degree away, since
  // the true image is continuous in the light direction.
  const ImageF v = ballAboveFloor(true);
  auto render = [&v](const glm::dvec3& toLight) {
    RenderRequest r = scene(v, IlluminationModel::ShadowVolume);
    r.lights[0].worldToLight = glm::normalize(toLight);
    r.width = r.height = 24;
    r.shadowVolume.coneSamples = 5;
    EffectGraph graph;
    return renderVolume(r, graph);
  };
  const double tilt = std::tan(0.1 * 3.14159265358979 / 180);
  for (const glm::dvec3& toLight : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 1e-6)}) {
    const RenderResult image = render(toLight);
    const glm::dvec3 off = toLight + tilt * glm::normalize(glm::cross(toLight, glm::dvec3(0.3, 0.5, 0.8)));
    const RenderResult near = render(off);
    double lit = 0, difference = 0;
    int covered = 0;
    for (std::size_t n = 0; n < image.color.size(); ++n) {
      const auto& c = image.color[n];
      ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a));
      if (c.a < 0.5f) continue;
      ++covered;
      lit += c.r;
      difference += std::abs(double(c.r) - double(near.color[n].r));
    }
    ASSERT_GT(covered, 100) << toLight.x << "," << toLight.y << "," << toLight.z; // the floor fills most of the view
    // Lit (the ambient term alone would be dark; a light from below lights nothing the camera
    // sees but the ambient, so that case asks only for the ambient level).
    const double minimum = toLight.z < 0 ? 0.02 : 0.1;
    EXPECT_GT(lit / covered, minimum) << toLight.x << "," << toLight.y << "," << toLight.z;
    // A tenth of a degree moves shadow edges by less than a pixel here: the mean change stays
    // a few percent of the mean brightness.
    EXPECT_LT(difference / covered, 0.05 * std::max(lit / covered, 0.05)) << toLight.x << "," << toLight.y << "," << toLight.z;
  }
}
