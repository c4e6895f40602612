#pragma once
/// Trilinear interpolation on a grid of at least 2 points per axis, clamped to the grid, for
/// the auxiliary grids (light volume, SH volume, AO histograms): `value(i, j, k)` reads one
/// grid point, whatever it stores.
#include <glm/glm.hpp>

#include <algorithm>
#include <array>

namespace tv {

template <typename Value>
auto trilinearGrid(const std::array<int, 3>& size, const glm::vec3& p, const Value& value) {
  const float x = std::clamp(p.x, 0.f, float(size[0] - 1)), y = std::clamp(p.y, 0.f, float(size[1] - 1)),
              z = std::clamp(p.z, 0.f, float(size[2] - 1));
  const int i = std::min(int(x), size[0] - 2), j = std::min(int(y), size[1] - 2), k = std::min(int(z), size[2] - 2);
  const float fx = x - float(i), fy = y - float(j), fz = z - float(k);
  const auto c00 = value(i, j, k) * (1 - fx) + value(i + 1, j, k) * fx;
  const auto c10 = value(i, j + 1, k) * (1 - fx) + value(i + 1, j + 1, k) * fx;
  const auto c01 = value(i, j, k + 1) * (1 - fx) + value(i + 1, j, k + 1) * fx;
  const auto c11 = value(i, j + 1, k + 1) * (1 - fx) + value(i + 1, j + 1, k + 1) * fx;
  return (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
}

/// Linear index of grid point (i, j, k), x fastest.
inline std::size_t gridIndex(const std::array<int, 3>& size, int i, int j, int k) {
  return std::size_t(i) + std::size_t(size[0]) * (std::size_t(j) + std::size_t(size[1]) * std::size_t(k));
}

} // namespace tv
