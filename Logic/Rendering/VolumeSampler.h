#pragma once
/// Samples an image at continuous voxel-index coordinates (voxel centres at integers):
/// trilinear or nearest, clamped to the grid. Templated on the voxel type so 8/16-bit
/// integer and float volumes share one kernel.
#include "Core/Image.h"
#include "Core/Inline.h"

#include <algorithm>
#include <cmath>

namespace tv {

enum class Interpolation { Nearest, Trilinear };

/// A point's grid cell and its place in it. Computed once per sample, it serves every
/// per-voxel field on the same grid (the scalars and their cached gradients).
struct GridCell {
  std::size_t base = 0;               ///< voxel (i, j, k)
  std::size_t dx = 0, dy = 0, dz = 0; ///< offsets to the next voxel along each axis (0 on a 1-voxel axis)
  float fx = 0, fy = 0, fz = 0;
};

/// The cell of continuous index p on an nx x ny x nz grid (x fastest), p clamped to the grid.
TV_INLINE GridCell gridCell(const glm::vec3& p, int nx, int ny, int nz) {
  const float x = std::clamp(p.x, 0.f, float(nx - 1)), y = std::clamp(p.y, 0.f, float(ny - 1)), z = std::clamp(p.z, 0.f, float(nz - 1));
  const int i = std::min(int(x), std::max(nx - 2, 0)), j = std::min(int(y), std::max(ny - 2, 0)), k = std::min(int(z), std::max(nz - 2, 0));
  const std::size_t strideY = std::size_t(nx), strideZ = std::size_t(nx) * std::size_t(ny);
  GridCell c;
  c.base = std::size_t(i) + strideY * std::size_t(j) + strideZ * std::size_t(k);
  c.dx = nx > 1 ? 1 : 0;
  c.dy = ny > 1 ? strideY : 0;
  c.dz = nz > 1 ? strideZ : 0;
  c.fx = x - float(i);
  c.fy = y - float(j);
  c.fz = z - float(k);
  return c;
}

/// Trilinear interpolation of a per-voxel field (scalars, vectors) at a cell.
template <typename Field>
TV_INLINE auto interpolateCell(const Field* field, const GridCell& c) {
  const Field* v = field + c.base;
  const auto c00 = v[0] * (1 - c.fx) + v[c.dx] * c.fx;
  const auto c10 = v[c.dy] * (1 - c.fx) + v[c.dy + c.dx] * c.fx;
  const auto c01 = v[c.dz] * (1 - c.fx) + v[c.dz + c.dx] * c.fx;
  const auto c11 = v[c.dz + c.dy] * (1 - c.fx) + v[c.dz + c.dy + c.dx] * c.fx;
  return (c00 * (1 - c.fy) + c10 * c.fy) * (1 - c.fz) + (c01 * (1 - c.fy) + c11 * c.fy) * c.fz;
}

template <typename T>
struct VolumeSampler {
  const T* voxels = nullptr;
  int nx = 0, ny = 0, nz = 0;
  std::size_t strideY = 0, strideZ = 0;

  int lastCellX = 0, lastCellY = 0, lastCellZ = 0; ///< max(n - 2, 0): the last cell's lowest corner
  std::size_t cellDx = 0, cellDy = 0, cellDz = 0;   ///< a cell's corner offsets (0 on a 1-voxel axis)

  explicit VolumeSampler(const Image<T>& image)
      : voxels(image.voxels.data()), nx(int(image.geometry.size[0])), ny(int(image.geometry.size[1])),
        nz(int(image.geometry.size[2])), strideY(image.geometry.size[0]), strideZ(image.geometry.size[0] * image.geometry.size[1]),
        lastCellX(std::max(nx - 2, 0)), lastCellY(std::max(ny - 2, 0)), lastCellZ(std::max(nz - 2, 0)), cellDx(nx > 1 ? 1 : 0),
        cellDy(ny > 1 ? strideY : 0), cellDz(nz > 1 ? strideZ : 0) {}

  float at(int i, int j, int k) const { return float(voxels[std::size_t(i) + strideY * std::size_t(j) + strideZ * std::size_t(k)]); }

  float nearest(const glm::vec3& p) const {
    const int i = std::clamp(int(std::floor(p.x + 0.5f)), 0, nx - 1);
    const int j = std::clamp(int(std::floor(p.y + 0.5f)), 0, ny - 1);
    const int k = std::clamp(int(std::floor(p.z + 0.5f)), 0, nz - 1);
    return at(i, j, k);
  }

  TV_INLINE GridCell cell(const glm::vec3& p) const { return gridCell(p, nx, ny, nz); }
  /// The cell of a point inside the grid's box [0, n - 1]^3 up to rounding (ray samples):
  /// the cell index is clamped, the point is not, so a fraction may leave [0, 1] by a
  /// rounding error (a negligible extrapolation) — fewer operations than `cell`.
  /// Split in two so a loop can test the cell (occupancy) before paying for the fractions.
  struct CellIndex {
    int i, j, k;
    std::size_t base;
  };
  TV_INLINE CellIndex cellIndexInside(const glm::vec3& p) const {
    // A point a rounding error below 0 truncates to 0; one that could only come from a bug
    // (below -1) wraps to a huge unsigned index and is clamped to the last cell: never outside.
    auto index = [](float v, int last) { return int(std::min(unsigned(int(v)), unsigned(last))); };
    const int i = index(p.x, lastCellX), j = index(p.y, lastCellY), k = index(p.z, lastCellZ);
    return {i, j, k, std::size_t(i) + strideY * std::size_t(j) + strideZ * std::size_t(k)};
  }
  TV_INLINE GridCell cellAt(const CellIndex& n, const glm::vec3& p) const {
    GridCell c;
    c.base = n.base;
    c.dx = cellDx;
    c.dy = cellDy;
    c.dz = cellDz;
    c.fx = p.x - float(n.i);
    c.fy = p.y - float(n.j);
    c.fz = p.z - float(n.k);
    return c;
  }
  TV_INLINE GridCell cellInside(const glm::vec3& p) const { return cellAt(cellIndexInside(p), p); }
  TV_INLINE float trilinearAt(const GridCell& c) const { return interpolateCell(voxels, c); }
  /// The cell's corner nearest to its point (what `nearest` reads, from the cell instead of
  /// the point: a few operations where both are computed).
  TV_INLINE float nearestAt(const GridCell& c) const {
    return float(voxels[c.base + (c.fx >= 0.5f ? c.dx : 0) + (c.fy >= 0.5f ? c.dy : 0) + (c.fz >= 0.5f ? c.dz : 0)]);
  }
  float trilinear(const glm::vec3& p) const { return trilinearAt(cell(p)); }

  float sample(const glm::vec3& p, Interpolation mode) const {
    return mode == Interpolation::Nearest ? nearest(p) : trilinear(p);
  }
};

} // namespace tv
