#pragma once
/// Real spherical harmonics up to band L = 3 (16 coefficients), shared by the SH lighting
/// model and the chapter-5 light-material work: evaluation (closed forms, and a general
/// associated-Legendre form as their check), projection of functions on the sphere
/// (exact quadrature or stratified sampling), and rotation of coefficients without
/// reprojection. Index i = l (l + 1) + m; orthonormal basis with the Condon-Shortley phase.
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace tv::sh {

constexpr int kBands = 4;
constexpr int kCoefficients = kBands * kBands;
using Coefficients = std::array<double, kCoefficients>;

constexpr int index(int l, int m) { return l * (l + 1) + m; }

/// All 16 basis functions at a unit direction (closed-form polynomials).
Coefficients evaluate(const glm::dvec3& direction);
/// Y_lm at a unit direction from the associated Legendre recurrence (any l).
double evaluateByRecurrence(int l, int m, const glm::dvec3& direction);

/// Projection of f onto bands 0..3 with Gauss-Legendre in cos(theta) times uniform phi:
/// exact for band-limited f of degree < 2 * points.
Coefficients projectQuadrature(const std::function<double(const glm::dvec3&)>& f, int points = 16);
/// Projection by stratified Monte Carlo: rows x columns strata in (cos(theta), phi), one
/// deterministic jittered sample each.
Coefficients projectStratified(const std::function<double(const glm::dvec3&)>& f, int rows, int columns,
                               std::uint64_t seed = 1);

/// A disk light of angular radius `radius` (radians) around +z with unit total power
/// (radiance 1 / solid angle): zonal, from the closed form of the integral of P_l.
Coefficients diskLight(double radius);
/// A constant environment of unit total power (radiance 1 / 4 pi): only band 0.
Coefficients uniformLight();

/// `count` directions evenly over the sphere (the spherical Fibonacci lattice: equal-area
/// bands in cos(theta), the golden angle in phi), each standing for 4 pi / count steradians.
/// Quasi-Monte Carlo: far less bias on smooth integrands than jittered strata of the same
/// count, and deterministic.
std::vector<glm::dvec3> sphereDirections(int count);

/// sum_i c_i Y_i(direction)
double reconstruct(const Coefficients& c, const glm::dvec3& direction);

/// The linear map on coefficients that rotates the represented function by `rotation`:
/// g(w) = f(rotation^T w). Per band a (2l+1)^2 block, found exactly by evaluating the band at
/// 2l+1 fixed directions before and after rotation (the band is closed under rotation).
class Rotation {
public:
  explicit Rotation(const glm::dmat3& rotation);
  Coefficients apply(const Coefficients& c) const;

private:
  std::array<std::array<double, 49>, kBands> blocks_{}; ///< row-major (2l+1) x (2l+1)
};

} // namespace tv::sh
