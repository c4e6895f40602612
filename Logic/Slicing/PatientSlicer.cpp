#include "Slicing/PatientSlicer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tv {

namespace {

constexpr float kOutside = std::numeric_limits<float>::quiet_NaN();

/// The radiological in-plane axes of each plane (see the header).
void planeVectors(SliceAxis axis, glm::dvec3& right, glm::dvec3& down) {
  switch (axis) {
  case SliceAxis::Axial: right = {1, 0, 0}, down = {0, 1, 0}; break;
  case SliceAxis::Coronal: right = {1, 0, 0}, down = {0, 0, -1}; break;
  default: right = {0, 1, 0}, down = {0, 0, -1}; break;
  }
}

/// Continuous voxel index -> the voxel it falls in, or false outside (half a voxel around the
/// corner voxel centres belongs to the volume, as its voxels' extent does).
bool nearestVoxel(const Geometry& g, const glm::dvec3& q, std::size_t& voxel) {
  std::array<long, 3> p{};
  for (int a = 0; a < 3; ++a) {
    p[std::size_t(a)] = long(std::floor(q[a] + 0.5));
    if (p[std::size_t(a)] < 0 || p[std::size_t(a)] >= long(g.size[std::size_t(a)])) return false;
  }
  voxel = std::size_t(p[0]) + g.size[0] * (std::size_t(p[1]) + g.size[1] * std::size_t(p[2]));
  return true;
}

float sampleIndex(const ImageF& volume, const glm::dvec3& q, SliceInterpolation interpolation) {
  const Geometry& g = volume.geometry;
  if (interpolation == SliceInterpolation::Nearest) {
    std::size_t voxel = 0;
    return nearestVoxel(g, q, voxel) ? volume.voxels[voxel] : kOutside;
  }
  std::array<std::size_t, 3> lo{}, hi{};
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const double n = double(g.size[std::size_t(a)]);
    if (!(q[a] >= -0.5 && q[a] <= n - 0.5)) return kOutside;
    // Within the outer half voxel the edge value holds (clamped), as a voxel's extent does.
    const double x = std::clamp(q[a], 0.0, n - 1);
    lo[std::size_t(a)] = std::size_t(x);
    hi[std::size_t(a)] = std::min(lo[std::size_t(a)] + 1, g.size[std::size_t(a)] - 1);
    f[std::size_t(a)] = x - double(lo[std::size_t(a)]);
  }
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) { return double(volume.voxels[i + g.size[0] * (j + g.size[1] * k)]); };
  const double c00 = at(lo[0], lo[1], lo[2]) * (1 - f[0]) + at(hi[0], lo[1], lo[2]) * f[0];
  const double c10 = at(lo[0], hi[1], lo[2]) * (1 - f[0]) + at(hi[0], hi[1], lo[2]) * f[0];
  const double c01 = at(lo[0], lo[1], hi[2]) * (1 - f[0]) + at(hi[0], lo[1], hi[2]) * f[0];
  const double c11 = at(lo[0], hi[1], hi[2]) * (1 - f[0]) + at(hi[0], hi[1], hi[2]) * f[0];
  return float((c00 * (1 - f[1]) + c10 * f[1]) * (1 - f[2]) + (c01 * (1 - f[1]) + c11 * f[1]) * f[2]);
}

/// Each pixel's continuous voxel index is affine in (u, v): the start and the two steps.
struct IndexWalk {
  glm::dvec3 start, du, dv;
  IndexWalk(const Geometry& g, const PatientSliceGrid& grid, const RigidTransform& gridToVolume) {
    const glm::dmat3 toIndex = glm::inverse(g.direction) * gridToVolume.rotation;
    start = g.worldToIndex(gridToVolume.apply(grid.origin));
    du = (toIndex * (grid.right * grid.pixelSpacing)) / g.spacing;
    dv = (toIndex * (grid.down * grid.pixelSpacing)) / g.spacing;
  }
  glm::dvec3 at(int u, int v) const { return start + double(u) * du + double(v) * dv; }
};

template <typename Pixel, typename PixelFunction>
void forEachRow(const PatientSliceGrid& grid, std::vector<Pixel>& out, const Pixel& fill, const PixelFunction& pixel) {
  out.assign(std::size_t(grid.width) * std::size_t(grid.height), fill);
  tbb::parallel_for(tbb::blocked_range<int>(0, grid.height), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v != rows.end(); ++v)
      for (int u = 0; u < grid.width; ++u) out[std::size_t(v) * std::size_t(grid.width) + std::size_t(u)] = pixel(u, v);
  });
}

} // namespace

glm::dvec3 PatientSliceGrid::normal() const {
  glm::dvec3 n(0.0);
  n[int(axis)] = 1;
  return n;
}

glm::dvec2 PatientSliceGrid::worldToPixel(const glm::dvec3& world) const {
  const glm::dvec3 d = world - origin;
  return {glm::dot(d, right) / pixelSpacing, glm::dot(d, down) / pixelSpacing};
}

int PatientSliceGrid::sliceIndex() const { return int(std::lround((position - firstSlice) / sliceStep)); }

std::array<glm::dvec3, 4> PatientSliceGrid::corners() const {
  const double r = double(width) - 0.5, b = double(height) - 0.5;
  return {pixelToWorld(-0.5, -0.5), pixelToWorld(r, -0.5), pixelToWorld(r, b), pixelToWorld(-0.5, b)};
}

PatientSliceGrid patientSliceGrid(const Geometry& volume, SliceAxis axis, const glm::dvec3& through, double pixelSpacing, int longSide) {
  PatientSliceGrid grid;
  grid.axis = axis;
  planeVectors(axis, grid.right, grid.down);
  const glm::dvec3 n = grid.normal();
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (const glm::dvec3& c : volume.cornerCentres()) {
    const glm::dvec3 p(glm::dot(c, grid.right), glm::dot(c, grid.down), glm::dot(c, n));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double smallest = std::min({volume.spacing.x, volume.spacing.y, volume.spacing.z});
  grid.pixelSpacing = pixelSpacing > 0 ? pixelSpacing : smallest;
  const double longest = std::max(hi.x - lo.x, hi.y - lo.y);
  if (longSide > 1 && longest > 0) grid.pixelSpacing = longest / double(longSide - 1);
  // The tolerance keeps an extent that is a whole number of pixels from losing its last one
  // to rounding.
  grid.width = int(std::floor((hi.x - lo.x) / grid.pixelSpacing + 1e-6)) + 1;
  grid.height = int(std::floor((hi.y - lo.y) / grid.pixelSpacing + 1e-6)) + 1;
  grid.position = through[int(axis)];
  grid.origin = lo.x * grid.right + lo.y * grid.down + grid.position * n;
  // Scrolling steps by the acquired slice distance of the axis closest to the normal.
  int closest = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(glm::dot(volume.direction[a], n)) > std::abs(glm::dot(volume.direction[closest], n))) closest = a;
  grid.sliceStep = volume.spacing[closest];
  grid.firstSlice = lo.z;
  grid.sliceCount = int(std::floor((hi.z - lo.z) / grid.sliceStep + 1e-6)) + 1;
  return grid;
}

std::vector<float> resliceValues(const ImageF& volume, const PatientSliceGrid& grid, SliceInterpolation interpolation,
                                 const RigidTransform& gridToVolume) {
  const IndexWalk walk(volume.geometry, grid, gridToVolume);
  std::vector<float> out;
  if (interpolation == SliceInterpolation::Nearest) {
    forEachRow(grid, out, 0.f, [&](int u, int v) { return sampleIndex(volume, walk.at(u, v), interpolation); });
    return out;
  }
  // Away from the border (most pixels) the eight neighbours exist: no clamping, fixed
  // strides; that keeps a 512 x 512 view at a few ms. The border goes through sampleIndex.
  const Geometry& g = volume.geometry;
  const std::size_t sy = g.size[0], sz = g.size[0] * g.size[1];
  const glm::dvec3 last(double(g.size[0]) - 1, double(g.size[1]) - 1, double(g.size[2]) - 1);
  const float* data = volume.voxels.data();
  forEachRow(grid, out, 0.f, [&](int u, int v) {
    const glm::dvec3 q = walk.at(u, v);
    if (!(q.x >= 0 && q.y >= 0 && q.z >= 0 && q.x < last.x && q.y < last.y && q.z < last.z)) return sampleIndex(volume, q, interpolation);
    const std::size_t i = std::size_t(q.x), j = std::size_t(q.y), k = std::size_t(q.z);
    const float fx = float(q.x - double(i)), fy = float(q.y - double(j)), fz = float(q.z - double(k));
    const float* p = data + i + sy * j + sz * k;
    const float c00 = p[0] + (p[1] - p[0]) * fx, c10 = p[sy] + (p[sy + 1] - p[sy]) * fx;
    const float c01 = p[sz] + (p[sz + 1] - p[sz]) * fx, c11 = p[sz + sy] + (p[sz + sy + 1] - p[sz + sy]) * fx;
    const float c0 = c00 + (c10 - c00) * fy, c1 = c01 + (c11 - c01) * fy;
    return c0 + (c1 - c0) * fz;
  });
  return out;
}

std::vector<std::uint8_t> resliceLabels(const ImageU8& labels, const PatientSliceGrid& grid, const RigidTransform& gridToVolume) {
  const IndexWalk walk(labels.geometry, grid, gridToVolume);
  std::vector<std::uint8_t> out;
  forEachRow(grid, out, std::uint8_t(0), [&](int u, int v) {
    std::size_t voxel = 0;
    return nearestVoxel(labels.geometry, walk.at(u, v), voxel) ? labels.voxels[voxel] : std::uint8_t(0);
  });
  return out;
}

float sampleAt(const ImageF& volume, const glm::dvec3& world, SliceInterpolation interpolation, const RigidTransform& worldToVolume) {
  return sampleIndex(volume, volume.geometry.worldToIndex(worldToVolume.apply(world)), interpolation);
}

std::uint8_t labelAt(const ImageU8& labels, const glm::dvec3& world) {
  std::size_t voxel = 0;
  return nearestVoxel(labels.geometry, labels.geometry.worldToIndex(world), voxel) ? labels.voxels[voxel] : std::uint8_t(0);
}

} // namespace tv
