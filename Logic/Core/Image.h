#pragma once
/// A typed voxel buffer with its world geometry. Voxels are stored with i fastest, then j, k.
#include "Core/Geometry.h"

#include <cstdint>
#include <vector>

namespace tv {

template <typename T>
struct Image {
  using ValueType = T;
  Geometry geometry;
  std::vector<T> voxels;

  Image() = default;
  explicit Image(const Geometry& g, T fill = T{}) : geometry(g), voxels(g.voxelCount(), fill) {}

  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return i + geometry.size[0] * (j + geometry.size[1] * k);
  }
  T& at(std::size_t i, std::size_t j, std::size_t k) { return voxels[index(i, j, k)]; }
  const T& at(std::size_t i, std::size_t j, std::size_t k) const { return voxels[index(i, j, k)]; }
  bool empty() const { return voxels.empty(); }
};

using ImageF = Image<float>;
using ImageU8 = Image<std::uint8_t>;
using ImageS16 = Image<std::int16_t>;

} // namespace tv
