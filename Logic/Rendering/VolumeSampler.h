#pragma once
/// Samples an image at continuous voxel-index coordinates (voxel centres at integers):
/// trilinear or nearest, clamped to the grid. Templated on the voxel type so 8/16-bit
/// integer and float volumes share one kernel.
#include "Core/Image.h"

#include <algorithm>
#include <cmath>

namespace tv {

enum class Interpolation { Nearest, Trilinear };

template <typename T>
struct VolumeSampler {
  const T* voxels = nullptr;
  int nx = 0, ny = 0, nz = 0;
  std::size_t strideY = 0, strideZ = 0;

  explicit VolumeSampler(const Image<T>& image)
      : voxels(image.voxels.data()), nx(int(image.geometry.size[0])), ny(int(image.geometry.size[1])),
        nz(int(image.geometry.size[2])), strideY(image.geometry.size[0]), strideZ(image.geometry.size[0] * image.geometry.size[1]) {}

  float at(int i, int j, int k) const { return float(voxels[std::size_t(i) + strideY * std::size_t(j) + strideZ * std::size_t(k)]); }

  float nearest(const glm::vec3& p) const {
    const int i = std::clamp(int(std::floor(p.x + 0.5f)), 0, nx - 1);
    const int j = std::clamp(int(std::floor(p.y + 0.5f)), 0, ny - 1);
    const int k = std::clamp(int(std::floor(p.z + 0.5f)), 0, nz - 1);
    return at(i, j, k);
  }

  float trilinear(const glm::vec3& p) const {
    const float x = std::clamp(p.x, 0.f, float(nx - 1)), y = std::clamp(p.y, 0.f, float(ny - 1)),
                z = std::clamp(p.z, 0.f, float(nz - 1));
    const int i = std::min(int(x), std::max(nx - 2, 0)), j = std::min(int(y), std::max(ny - 2, 0)),
              k = std::min(int(z), std::max(nz - 2, 0));
    const int i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1), k1 = std::min(k + 1, nz - 1);
    const float fx = x - float(i), fy = y - float(j), fz = z - float(k);
    const float c00 = at(i, j, k) * (1 - fx) + at(i1, j, k) * fx;
    const float c10 = at(i, j1, k) * (1 - fx) + at(i1, j1, k) * fx;
    const float c01 = at(i, j, k1) * (1 - fx) + at(i1, j, k1) * fx;
    const float c11 = at(i, j1, k1) * (1 - fx) + at(i1, j1, k1) * fx;
    return (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
  }

  float sample(const glm::vec3& p, Interpolation mode) const {
    return mode == Interpolation::Nearest ? nearest(p) : trilinear(p);
  }
};

} // namespace tv
