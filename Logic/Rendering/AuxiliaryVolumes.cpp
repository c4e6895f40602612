#include "Rendering/AuxiliaryVolumes.h"

#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tv {

template <typename T>
GradientVolume GradientVolume::build(const Image<T>& volume, const TransferFunctionTable& table) {
  GradientVolume g;
  g.size = volume.geometry.size;
  const int nx = int(g.size[0]), ny = int(g.size[1]), nz = int(g.size[2]);
  g.gradients.resize(volume.voxels.size());
  const VolumeSampler<T> sampler(volume);
  auto alpha = [&](int i, int j, int k) {
    return table.lookup(sampler.at(std::clamp(i, 0, nx - 1), std::clamp(j, 0, ny - 1), std::clamp(k, 0, nz - 1))).a;
  };
  tbb::parallel_for(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        g.gradients[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * std::size_t(k))] =
            0.5f * glm::vec3(alpha(i + 1, j, k) - alpha(i - 1, j, k), alpha(i, j + 1, k) - alpha(i, j - 1, k),
                             alpha(i, j, k + 1) - alpha(i, j, k - 1));
  });
  return g;
}

glm::vec3 GradientVolume::trilinear(const glm::vec3& p) const {
  const int nx = int(size[0]), ny = int(size[1]), nz = int(size[2]);
  const float x = std::clamp(p.x, 0.f, float(nx - 1)), y = std::clamp(p.y, 0.f, float(ny - 1)), z = std::clamp(p.z, 0.f, float(nz - 1));
  const int i = std::min(int(x), std::max(nx - 2, 0)), j = std::min(int(y), std::max(ny - 2, 0)), k = std::min(int(z), std::max(nz - 2, 0));
  const int i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1), k1 = std::min(k + 1, nz - 1);
  const float fx = x - float(i), fy = y - float(j), fz = z - float(k);
  auto at = [&](int a, int b, int c) { return gradients[std::size_t(a) + std::size_t(nx) * (std::size_t(b) + std::size_t(ny) * std::size_t(c))]; };
  const glm::vec3 c00 = glm::mix(at(i, j, k), at(i1, j, k), fx), c10 = glm::mix(at(i, j1, k), at(i1, j1, k), fx);
  const glm::vec3 c01 = glm::mix(at(i, j, k1), at(i1, j, k1), fx), c11 = glm::mix(at(i, j1, k1), at(i1, j1, k1), fx);
  return glm::mix(glm::mix(c00, c10, fy), glm::mix(c01, c11, fy), fz);
}

template <typename T>
BrickMinMax BrickMinMax::build(const Image<T>& volume, int brickSize) {
  BrickMinMax b;
  b.brickSize = brickSize;
  const auto& size = volume.geometry.size;
  for (int a = 0; a < 3; ++a) b.bricks[std::size_t(a)] = int((size[std::size_t(a)] + std::size_t(brickSize) - 1) / std::size_t(brickSize));
  const std::size_t count = std::size_t(b.bricks[0]) * std::size_t(b.bricks[1]) * std::size_t(b.bricks[2]);
  b.minimum.assign(count, 0.f);
  b.maximum.assign(count, 0.f);
  const VolumeSampler<T> sampler(volume);
  tbb::parallel_for(0, b.bricks[2], [&](int bk) {
    for (int bj = 0; bj < b.bricks[1]; ++bj)
      for (int bi = 0; bi < b.bricks[0]; ++bi) {
        float lo = INFINITY, hi = -INFINITY;
        // One voxel of overlap: a sample in the brick interpolates up to the next voxel.
        const int i0 = bi * brickSize, j0 = bj * brickSize, k0 = bk * brickSize;
        const int i1 = std::min(i0 + brickSize, int(size[0]) - 1), j1 = std::min(j0 + brickSize, int(size[1]) - 1),
                  k1 = std::min(k0 + brickSize, int(size[2]) - 1);
        for (int k = k0; k <= k1; ++k)
          for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
              const float v = sampler.at(i, j, k);
              lo = std::min(lo, v);
              hi = std::max(hi, v);
            }
        b.minimum[b.index(bi, bj, bk)] = lo;
        b.maximum[b.index(bi, bj, bk)] = hi;
      }
  });
  return b;
}

#define TV_INSTANTIATE(T)                                                                      \
  template GradientVolume GradientVolume::build<T>(const Image<T>&, const TransferFunctionTable&); \
  template BrickMinMax BrickMinMax::build<T>(const Image<T>&, int);
TV_INSTANTIATE(float)
TV_INSTANTIATE(std::uint8_t)
TV_INSTANTIATE(std::uint16_t)
TV_INSTANTIATE(std::int16_t)
#undef TV_INSTANTIATE

std::vector<std::uint8_t> classifyBricks(const BrickMinMax& bricks, const TransferFunctionTable& table) {
  // Per table cell the largest alpha of the cell and its neighbour, so that the check
  // matches the table's own linear lookup exactly.
  std::vector<std::uint8_t> visible(bricks.minimum.size());
  const int last = int(table.entries.size()) - 1;
  for (std::size_t n = 0; n < visible.size(); ++n) {
    const int a = std::clamp(int(std::floor((bricks.minimum[n] - table.lo) * table.scale)), 0, last);
    const int b = std::clamp(int(std::ceil((bricks.maximum[n] - table.lo) * table.scale)), 0, last);
    float best = 0.f;
    for (int i = a; i <= b; ++i) best = std::max(best, table.entries[std::size_t(i)].a);
    visible[n] = best > 0.f;
  }
  return visible;
}

} // namespace tv
