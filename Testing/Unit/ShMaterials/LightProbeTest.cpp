// Light probes of sh-materials against analytic projections and the SH rotation.
#include "Core/Error.h"
#include "Core/Resources.h"
#include "IO/PngIO.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {
constexpr double kPi = 3.14159265358979323846;

glm::dmat3 rotationAbout(const glm::dvec3& axis, double angle) {
  const glm::dvec3 a = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle);
  const glm::dmat3 k(0, a.z, -a.y, -a.z, 0, a.x, a.y, -a.x, 0); // columns: the cross-product matrix
  return glm::dmat3(1.0) + s * k + (1 - c) * k * k;
}
} // namespace

TEST(LightProbe, A_constant_lat_long_map_projects_to_the_analytic_DC_coefficient_and_nothing_else) {
  // c_00 = L * integral of Y_00 = L * 4 pi / (2 sqrt(pi)) = 2 sqrt(pi) L.
  const glm::dvec3 radiance(0.25, 0.5, 1.0);
  const LightProbe p = LightProbe::fromLatLong(64, 32, [&](int, int) { return radiance; });
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p.rgb[std::size_t(c)][0], 2.0 * std::sqrt(kPi) * radiance[c], 1e-12);
    for (int k = 1; k < 16; ++k) EXPECT_NEAR(p.rgb[std::size_t(c)][std::size_t(k)], 0.0, 2e-3 * radiance[c]) << k;
  }
  EXPECT_NEAR(p.power().b, 4.0 * kPi, 1e-12);
}

TEST(LightProbe, Projecting_a_rotated_probe_equals_rotating_its_SH_coefficients) {
  for (const std::string name : {"sky", "studio"}) {
    const glm::dmat3 r = rotationAbout({0.3, -0.5, 0.8}, 1.1);
    const int w = 512, h = 256;
    const LightProbe direct = LightProbe::fromLatLong(w, h, [&](int x, int y) { return proceduralProbe(name, latLongDirection(x, y, w, h)); });
    const LightProbe turned = LightProbe::fromLatLong(
        w, h, [&](int x, int y) { return proceduralProbe(name, glm::transpose(r) * latLongDirection(x, y, w, h)); });
    const LightProbe rotated = direct.rotated(r);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 16; ++k)
        EXPECT_NEAR(rotated.rgb[std::size_t(c)][std::size_t(k)], turned.rgb[std::size_t(c)][std::size_t(k)], 5e-3) << name << " " << c << " " << k;
  }
}

TEST(LightProbe, The_disk_probe_lights_a_white_surface_facing_it_to_one_minus_ambient_plus_ambient) {
  // Irradiance / pi from the SH of a clamped cosine about the normal: sum_l A_l / pi * sum_m Y_lm(n) L_lm
  // with A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4 (Ramamoorthi and Hanrahan 2001).
  const glm::dvec3 toLight = glm::normalize(glm::dvec3(0.2, -0.4, 0.9));
  const LightProbe p = LightProbe::disk(toLight, 0.05, glm::dvec3(1.0), 0.25);
  const sh::Coefficients y = sh::evaluate(toLight);
  const double a[4] = {kPi, 2 * kPi / 3, kPi / 4, 0};
  double reflected = 0;
  for (int l = 0; l < 4; ++l)
    for (int m = -l; m <= l; ++m) reflected += a[l] / kPi * y[std::size_t(sh::index(l, m))] * p.rgb[0][std::size_t(sh::index(l, m))];
  // Bands 0..3 of a clamped cosine against a (nearly) point light: (1/4 + 1/2 + 5/16) of the
  // light's part instead of 1 (the ringing of the truncated cosine), plus the ambient exactly.
  EXPECT_NEAR(reflected, 0.75 * (0.25 + 0.5 + 5.0 / 16.0) + 0.25, 0.005);
}

TEST(LightProbe, The_shipped_probes_are_what_the_generator_writes_and_project_like_their_functions) {
  for (const std::string name : {"sky", "studio"}) {
    const RgbImage shipped = readPng(resourcesFolder() + "/LightProbes/" + name + ".png");
    ASSERT_EQ(shipped.width, 256);
    ASSERT_EQ(shipped.height, 128);
    EXPECT_EQ(shipped.rgb, proceduralProbeImage(name, 256, 128)) << name << ": rerun tv_make_light_probes Resources/LightProbes";
    const LightProbe loaded = LightProbe::load(name);
    const LightProbe exact = LightProbe::fromLatLong(256, 128, [&](int x, int y) { return proceduralProbe(name, latLongDirection(x, y, 256, 128)); });
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 16; ++k) EXPECT_NEAR(loaded.rgb[std::size_t(c)][std::size_t(k)], exact.rgb[std::size_t(c)][std::size_t(k)], 0.01);
  }
}

TEST(LightProbe, A_missing_or_non_PNG_probe_is_an_input_error_naming_the_file) {
  try {
    LightProbe::load("/nonexistent/probe.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/probe.png"), std::string::npos);
  }
}
