// Real spherical harmonics up to band 3 against independent references.
#include "Fixtures/TestFixtures.h"

#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tv;

namespace {
glm::dvec3 randomDirection(std::mt19937& engine) {
  std::normal_distribution<double> n;
  return glm::normalize(glm::dvec3(n(engine), n(engine), n(engine)));
}
} // namespace

TEST(SphericalHarmonics, The_real_basis_is_orthonormal_by_exact_quadrature_to_1e_12) {
  for (int a = 0; a < sh::kCoefficients; ++a) {
    const sh::Coefficients c = sh::projectQuadrature([a](const glm::dvec3& w) { return sh::evaluate(w)[std::size_t(a)]; }, 16);
    for (int b = 0; b < sh::kCoefficients; ++b) EXPECT_NEAR(c[std::size_t(b)], a == b ? 1.0 : 0.0, 1e-12) << a << "," << b;
  }
}

TEST(SphericalHarmonics, Closed_forms_match_the_associated_Legendre_definition_for_l_up_to_3) {
  std::mt19937 engine(5);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 w = randomDirection(engine);
    const sh::Coefficients y = sh::evaluate(w);
    for (int l = 0; l < sh::kBands; ++l)
      for (int m = -l; m <= l; ++m) EXPECT_NEAR(y[std::size_t(sh::index(l, m))], sh::evaluateByRecurrence(l, m, w), 1e-12) << l << "," << m;
  }
  // The poles, where phi is undefined.
  for (const glm::dvec3& pole : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1)})
    for (int l = 0; l < sh::kBands; ++l)
      for (int m = -l; m <= l; ++m) EXPECT_NEAR(sh::evaluate(pole)[std::size_t(sh::index(l, m))], sh::evaluateByRecurrence(l, m, pole), 1e-12);
}

TEST(SphericalHarmonics, Rotating_coefficients_equals_projecting_the_rotated_function) {
  // A smooth visibility-like function: a soft cap around a tilted axis.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  auto f = [&](const glm::dvec3& w) { return 1.0 / (1.0 + std::exp(-6.0 * (glm::dot(w, axis) - 0.2))); };
  const glm::dmat3 r = test::rotation(70, {1, 2, -1});
  const sh::Coefficients rotated = sh::Rotation(r).apply(sh::projectStratified(f, 192, 384, 3));
  const sh::Coefficients direct =
      sh::projectStratified([&](const glm::dvec3& w) { return f(glm::transpose(r) * w); }, 192, 384, 4);
  for (int k = 0; k < sh::kCoefficients; ++k) EXPECT_NEAR(rotated[std::size_t(k)], direct[std::size_t(k)], 1e-3) << k;
  // Exactly band-limited input: rotation is exact to rounding.
  const sh::Coefficients exactRotated = sh::Rotation(r).apply(sh::projectQuadrature(f, 16));
  const sh::Coefficients exactDirect = sh::projectQuadrature(
      [&](const glm::dvec3& w) { return sh::reconstruct(sh::projectQuadrature(f, 16), glm::transpose(r) * w); }, 16);
  for (int k = 0; k < sh::kCoefficients; ++k) EXPECT_NEAR(exactRotated[std::size_t(k)], exactDirect[std::size_t(k)], 1e-10) << k;
}

TEST(SphericalHarmonics, A_constant_visibility_projects_to_a_single_band_0_coefficient) {
  const sh::Coefficients c = sh::projectQuadrature([](const glm::dvec3&) { return 0.7; }, 8);
  EXPECT_NEAR(c[0], 0.7 * std::sqrt(4.0 * 3.14159265358979323846), 1e-12);
  for (int k = 1; k < sh::kCoefficients; ++k) EXPECT_NEAR(c[std::size_t(k)], 0.0, 1e-13) << k;
  EXPECT_NEAR(sh::reconstruct(c, glm::dvec3(0, 1, 0)), 0.7, 1e-12);
}

TEST(SphericalHarmonics, The_disk_light_tends_to_a_delta_and_to_the_uniform_light_at_its_limits) {
  // A vanishing disk of unit power is a delta at +z: coefficient l0 -> Y_l0(+z), others 0.
  const sh::Coefficients tiny = sh::diskLight(1e-4);
  const sh::Coefficients atPole = sh::evaluate(glm::dvec3(0, 0, 1));
  for (int i = 0; i < sh::kCoefficients; ++i) EXPECT_NEAR(tiny[std::size_t(i)], atPole[std::size_t(i)], 1e-6) << i;
  // A disk of radius pi is the whole sphere.
  const sh::Coefficients whole = sh::diskLight(3.14159265358979323846);
  const sh::Coefficients uniform = sh::uniformLight();
  for (int i = 0; i < sh::kCoefficients; ++i) EXPECT_NEAR(whole[std::size_t(i)], uniform[std::size_t(i)], 1e-9) << i;
  EXPECT_NEAR(uniform[0], 1.0 / (2.0 * std::sqrt(3.14159265358979323846)), 1e-15); // (1 / 4 pi) 4 pi Y_00
}

TEST(SphericalHarmonics, The_disk_light_matches_a_fine_projection_of_its_indicator) {
  // Independent check of the closed form: a stratified projection of the indicator of a
  // 30-degree cap with radiance 1 / solid angle (discontinuous, so a loose tolerance).
  const double radius = 3.14159265358979323846 / 6, solid = 2 * 3.14159265358979323846 * (1 - std::cos(radius));
  const sh::Coefficients reference = sh::projectStratified(
      [&](const glm::dvec3& w) { return w.z >= std::cos(radius) ? 1.0 / solid : 0.0; }, 400, 800);
  const sh::Coefficients disk = sh::diskLight(radius);
  for (int i = 0; i < sh::kCoefficients; ++i) EXPECT_NEAR(disk[std::size_t(i)], reference[std::size_t(i)], 2e-3) << i;
}
