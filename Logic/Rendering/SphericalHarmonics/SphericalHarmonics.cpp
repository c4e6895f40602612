#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace tv::sh {

namespace {

constexpr double kPi = 3.14159265358979323846;

double factorial(int n) {
  double f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

/// Associated Legendre P_l^m(x), m >= 0, with the Condon-Shortley phase (-1)^m.
double legendre(int l, int m, double x) {
  double pmm = 1.0;
  if (m > 0) {
    const double s = std::sqrt((1.0 - x) * (1.0 + x));
    double fact = 1.0;
    for (int i = 1; i <= m; ++i) {
      pmm *= -fact * s;
      fact += 2.0;
    }
  }
  if (l == m) return pmm;
  double pmmp1 = x * (2.0 * m + 1.0) * pmm;
  if (l == m + 1) return pmmp1;
  double pll = 0.0;
  for (int ll = m + 2; ll <= l; ++ll) {
    pll = ((2.0 * ll - 1.0) * x * pmmp1 - (ll + m - 1.0) * pmm) / (ll - m);
    pmm = pmmp1;
    pmmp1 = pll;
  }
  return pll;
}

/// Solves A x = b for a small dense system (Gaussian elimination, partial pivoting).
std::vector<double> solve(std::vector<double> a, std::vector<double> b, int n, int rhs) {
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[std::size_t(r * n + c)]) > std::abs(a[std::size_t(pivot * n + c)])) pivot = r;
    for (int k = 0; k < n; ++k) std::swap(a[std::size_t(c * n + k)], a[std::size_t(pivot * n + k)]);
    for (int k = 0; k < rhs; ++k) std::swap(b[std::size_t(c * rhs + k)], b[std::size_t(pivot * rhs + k)]);
    const double d = a[std::size_t(c * n + c)];
    if (std::abs(d) < 1e-12) throw std::runtime_error("SH rotation: singular sample set");
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = a[std::size_t(r * n + c)] / d;
      for (int k = 0; k < n; ++k) a[std::size_t(r * n + k)] -= f * a[std::size_t(c * n + k)];
      for (int k = 0; k < rhs; ++k) b[std::size_t(r * rhs + k)] -= f * b[std::size_t(c * rhs + k)];
    }
  }
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < rhs; ++k) b[std::size_t(r * rhs + k)] /= a[std::size_t(r * n + r)];
  return b;
}

/// P_n(x) and its derivative, by the three-term recurrence.
std::pair<double, double> legendreWithDerivative(int n, double x) {
  double p0 = 1, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return {p1, n * (x * p1 - p0) / (x * x - 1.0)};
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(std::size_t(n));
  weights.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    for (int iteration = 0; iteration < 100; ++iteration) {
      const auto [p, derivative] = legendreWithDerivative(n, x);
      const double dx = p / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double derivative = legendreWithDerivative(n, x).second;
    nodes[std::size_t(i)] = x;
    weights[std::size_t(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

glm::dvec3 direction(double cosTheta, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  return glm::dvec3(s * std::cos(phi), s * std::sin(phi), cosTheta);
}

} // namespace

Coefficients evaluate(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  return {0.282094791773878143,
          -0.488602511902919921 * y,
          0.488602511902919921 * z,
          -0.488602511902919921 * x,
          1.092548430592079070 * x * y,
          -1.092548430592079070 * y * z,
          0.315391565252520002 * (3 * z * z - 1),
          -1.092548430592079070 * x * z,
          0.546274215296039535 * (x * x - y * y),
          -0.590043589926643510 * y * (3 * x * x - y * y),
          2.890611442640554055 * x * y * z,
          -0.457045799464465737 * y * (5 * z * z - 1),
          0.373176332590115391 * z * (5 * z * z - 3),
          -0.457045799464465737 * x * (5 * z * z - 1),
          1.445305721320277027 * z * (x * x - y * y),
          -0.590043589926643510 * x * (x * x - 3 * y * y)};
}

double evaluateByRecurrence(int l, int m, const glm::dvec3& d) {
  const double cosTheta = std::clamp(d.z, -1.0, 1.0);
  const double phi = std::atan2(d.y, d.x);
  const int am = std::abs(m);
  const double k = std::sqrt((2.0 * l + 1.0) / (4.0 * kPi) * factorial(l - am) / factorial(l + am));
  if (m == 0) return k * legendre(l, 0, cosTheta);
  // Real form with the Condon-Shortley phase kept in P: sqrt(2) K P cos(m phi) / sin(|m| phi).
  return m > 0 ? std::sqrt(2.0) * k * std::cos(m * phi) * legendre(l, m, cosTheta)
               : std::sqrt(2.0) * k * std::sin(am * phi) * legendre(l, am, cosTheta);
}

Coefficients projectQuadrature(const std::function<double(const glm::dvec3&)>& f, int points) {
  std::vector<double> nodes, weights;
  gaussLegendre(points, nodes, weights);
  const int columns = 2 * points;
  Coefficients c{};
  for (int i = 0; i < points; ++i)
    for (int j = 0; j < columns; ++j) {
      const glm::dvec3 w = direction(nodes[std::size_t(i)], 2.0 * kPi * (j + 0.5) / columns);
      const double weight = weights[std::size_t(i)] * 2.0 * kPi / columns;
      const double value = f(w) * weight;
      const Coefficients y = evaluate(w);
      for (int k = 0; k < kCoefficients; ++k) c[std::size_t(k)] += value * y[std::size_t(k)];
    }
  return c;
}

Coefficients projectStratified(const std::function<double(const glm::dvec3&)>& f, int rows, int columns, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  auto uniform = [&] { return double(engine() >> 11) * (1.0 / 9007199254740992.0); };
  Coefficients c{};
  const double weight = 4.0 * kPi / (double(rows) * columns);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const glm::dvec3 w = direction(-1.0 + 2.0 * (i + uniform()) / rows, 2.0 * kPi * (j + uniform()) / columns);
      const double value = f(w) * weight;
      const Coefficients y = evaluate(w);
      for (int k = 0; k < kCoefficients; ++k) c[std::size_t(k)] += value * y[std::size_t(k)];
    }
  return c;
}

Coefficients diskLight(double radius) {
  // Y_l0 = sqrt((2l + 1) / 4 pi) P_l(cos theta); the integral of P_l over [c, 1] is
  // (P_{l-1}(c) - P_{l+1}(c)) / (2l + 1) for l >= 1 and 1 - c for l = 0.
  const double c = std::cos(std::clamp(radius, 1e-6, kPi));
  const double radiance = 1.0 / (2.0 * kPi * (1.0 - c));
  Coefficients out{};
  for (int l = 0; l < kBands; ++l) {
    const double integral = l == 0 ? 1.0 - c : (legendre(l - 1, 0, c) - legendre(l + 1, 0, c)) / (2.0 * l + 1.0);
    out[std::size_t(index(l, 0))] = 2.0 * kPi * radiance * std::sqrt((2.0 * l + 1.0) / (4.0 * kPi)) * integral;
  }
  return out;
}

Coefficients uniformLight() {
  Coefficients out{};
  out[0] = 1.0 / (4.0 * kPi) * 4.0 * kPi * 0.5 / std::sqrt(kPi); // (1 / 4 pi) * integral of Y_00
  return out;
}

std::vector<glm::dvec3> sphereDirections(int count) {
  std::vector<glm::dvec3> out;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < std::max(1, count); ++i) out.push_back(direction(1.0 - (2.0 * i + 1.0) / std::max(1, count), golden * i));
  return out;
}

double reconstruct(const Coefficients& c, const glm::dvec3& d) {
  const Coefficients y = evaluate(d);
  double sum = 0;
  for (int k = 0; k < kCoefficients; ++k) sum += c[std::size_t(k)] * y[std::size_t(k)];
  return sum;
}

Rotation::Rotation(const glm::dmat3& rotation) {
  // Fixed, generic sample directions (a spiral) for each band.
  const glm::dmat3 inverse = glm::transpose(rotation);
  for (int l = 0; l < kBands; ++l) {
    const int n = 2 * l + 1;
    std::vector<double> before(std::size_t(n * n)), after(std::size_t(n * n));
    for (int s = 0; s < n; ++s) {
      const double z = 1.0 - 2.0 * (s + 0.5) / n * 0.9 - 0.05, phi = 2.399963229728653 * (s + 1) + 0.3 * l;
      const glm::dvec3 w = direction(z, phi);
      const Coefficients y = evaluate(w), yRotated = evaluate(inverse * w);
      for (int m = -l; m <= l; ++m) {
        before[std::size_t(s * n + m + l)] = y[std::size_t(index(l, m))];
        after[std::size_t(s * n + m + l)] = yRotated[std::size_t(index(l, m))];
      }
    }
    // g(w_s) = sum_m c_m Y_m(R^T w_s) = sum_m' c'_m' Y_m'(w_s): before * M = after, so
    // c' = M c with M = before^-1 after (rows: new coefficients).
    const std::vector<double> m = solve(before, after, n, n);
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < n; ++k) blocks_[std::size_t(l)][std::size_t(r * n + k)] = m[std::size_t(r * n + k)];
  }
}

Coefficients Rotation::apply(const Coefficients& c) const {
  Coefficients out{};
  for (int l = 0; l < kBands; ++l) {
    const int n = 2 * l + 1;
    for (int r = 0; r < n; ++r) {
      double sum = 0;
      for (int k = 0; k < n; ++k) sum += blocks_[std::size_t(l)][std::size_t(r * n + k)] * c[std::size_t(l * l + k)];
      out[std::size_t(l * l + r)] = sum;
    }
  }
  return out;
}

} // namespace tv::sh
