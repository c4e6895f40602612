#include "Tumor/MinimumVolumeEllipsoid.h"

#include "Core/Error.h"
#include "Core/ItkMatrix.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}
#include <itkMatrix.h>
#include <itkSymmetricEigenAnalysis.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace tv {

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dmat4 outer(const glm::dvec4& q) {
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c) m[c] = q * q[c];
  return m;
}

glm::dmat4 liftedScatter(const std::vector<glm::dvec4>& q, const std::vector<double>& u) {
  glm::dmat4 x(0.0);
  for (std::size_t i = 0; i < q.size(); ++i)
    if (u[i] > 0) x += outer(q[i]) * u[i];
  return x;
}

} // namespace

Ellipsoid minimumVolumeEllipsoid(const std::vector<glm::dvec3>& points, const MveeSettings& settings) {
  const std::size_t n = points.size();
  if (n < 4) throw InputError("ellipsoid", "needs at least 4 points, got " + std::to_string(n));
  constexpr double d = 3.0;
  // Centre the points for conditioning; the lifted points are (p - mean, 1).
  glm::dvec3 mean(0.0);
  for (const auto& p : points) mean += p;
  mean /= double(n);
  std::vector<glm::dvec4> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = glm::dvec4(points[i] - mean, 1.0);

  std::vector<double> u(n, 1.0 / double(n));
  glm::dmat4 x = liftedScatter(q, u);
  std::vector<double> m(n);
  Ellipsoid e;
  e.points = n;
  for (int it = 0; it < settings.maxIterations; ++it) {
    if (it % 64 == 63) x = liftedScatter(q, u); // refresh the rank-one updates
    const glm::dmat4 xInverse = glm::inverse(x);
    std::size_t best = 0, worst = n;
    for (std::size_t i = 0; i < n; ++i) {
      m[i] = glm::dot(q[i], xInverse * q[i]);
      if (m[i] > m[best]) best = i;
      if (u[i] > 0 && (worst == n || m[i] < m[worst])) worst = i;
    }
    const double gap = m[best] / (d + 1.0) - 1.0;
    e.iterations = it;
    if (gap <= settings.tolerance) {
      e.converged = true;
      break;
    }
    std::size_t j = best;
    double step = (m[best] - d - 1.0) / ((d + 1.0) * (m[best] - 1.0));
    if (settings.awaySteps && worst != n && (d + 1.0 - m[worst]) > (m[best] - d - 1.0)) {
      // Away step: take weight off the point that is deepest inside.
      j = worst;
      const double limit = -u[j] / (1.0 - u[j]);
      step = m[j] > 1.0 + 1e-12 ? std::max((m[j] - d - 1.0) / ((d + 1.0) * (m[j] - 1.0)), limit) : limit;
    }
    for (double& w : u) w *= (1.0 - step);
    u[j] = std::max(0.0, u[j] + step);
    x = x * (1.0 - step) + outer(q[j]) * step;
  }

  glm::dvec3 center(0.0);
  for (std::size_t i = 0; i < n; ++i) center += glm::dvec3(q[i]) * u[i];
  glm::dmat3 scatter(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 r = glm::dvec3(q[i]) - center;
    for (int c = 0; c < 3; ++c) scatter[c] += r * (r[c] * u[i]);
  }
  glm::dmat3 shape = glm::inverse(scatter) / d;
  // Scale so that every point is inside: the tolerance bounds this factor by 1 + tolerance.
  double worstLevel = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 r = glm::dvec3(q[i]) - center;
    worstLevel = std::max(worstLevel, glm::dot(r, shape * r));
  }
  if (worstLevel > 1.0) shape /= worstLevel * (1.0 + 1e-12);
  e.center = center + mean;
  e.shape = shape;

  // Axes and semi-axes from the eigen decomposition of the shape matrix (ITK).
  const itk::Matrix<double, 3, 3> a = toItkMatrix(shape);
  itk::Matrix<double, 3, 3> vectors;
  itk::FixedArray<double, 3> values;
  itk::SymmetricEigenAnalysis<itk::Matrix<double, 3, 3>, itk::FixedArray<double, 3>, itk::Matrix<double, 3, 3>> eigen(3);
  eigen.SetOrderEigenValues(true); // ascending eigenvalues = descending radii
  eigen.ComputeEigenValuesAndVectors(a, values, vectors);
  for (int k = 0; k < 3; ++k) {
    e.radii[k] = 1.0 / std::sqrt(values[k]);
    for (int r = 0; r < 3; ++r) e.axes[k][r] = vectors(k, r); // ITK: eigenvectors are rows
  }
  e.volumeMm3 = 4.0 / 3.0 * kPi * e.radii.x * e.radii.y * e.radii.z;
  return e;
}

std::vector<glm::dvec3> voxelCorners(const std::vector<std::array<int, 3>>& voxels, const Geometry& geometry) {
  // A corner is identified by the integer grid point it sits on; pack (i, j, k) in 63 bits.
  std::vector<std::uint64_t> keys;
  keys.reserve(voxels.size() * 8);
  for (const auto& v : voxels)
    for (int c = 0; c < 8; ++c) {
      const std::uint64_t i = std::uint64_t(v[0] + (c & 1)), j = std::uint64_t(v[1] + ((c >> 1) & 1)),
                          k = std::uint64_t(v[2] + ((c >> 2) & 1));
      keys.push_back((i << 42) | (j << 21) | k);
    }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<glm::dvec3> corners;
  corners.reserve(keys.size());
  const std::uint64_t mask = (1u << 21) - 1;
  for (std::uint64_t key : keys)
    corners.push_back(geometry.indexToWorld(
        glm::dvec3(double(key >> 42) - 0.5, double((key >> 21) & mask) - 0.5, double(key & mask) - 0.5)));
  return corners;
}

std::vector<glm::dvec3> convexHullVertices(const std::vector<glm::dvec3>& points) {
  std::vector<coordT> coordinates;
  coordinates.reserve(points.size() * 3);
  for (const auto& p : points) coordinates.insert(coordinates.end(), {p.x, p.y, p.z});
  qhT context;
  qhT* qh = &context;
  FILE* quiet = std::fopen("/dev/null", "w");
  qh_zero(qh, quiet);
  char options[] = "qhull Qt";
  const int status = qh_new_qhull(qh, 3, int(points.size()), coordinates.data(), False, options, nullptr, quiet);
  std::vector<glm::dvec3> vertices;
  if (status == 0) {
    vertexT* vertex;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      if (id >= 0) vertices.push_back(points[std::size_t(id)]);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  if (status != 0) throw InputError("convex hull", "qhull failed (status " + std::to_string(status) + ")");
  return vertices;
}

Ellipsoid componentEllipsoid(const std::vector<std::array<int, 3>>& voxels, const Geometry& geometry,
                             const MveeSettings& settings) {
  if (voxels.empty()) throw InputError("ellipsoid", "empty component");
  std::vector<glm::dvec3> corners = voxelCorners(voxels, geometry);
  if (settings.hullReduction) corners = convexHullVertices(corners);
  return minimumVolumeEllipsoid(corners, settings);
}

} // namespace tv
