#pragma once
/// Auxiliary structures the ray caster may use, each built by the effect graph only when a
/// requested effect needs it.
#include "Core/Image.h"
#include "Rendering/TransferFunction.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tv {

/// Central-difference gradient of the classified opacity, per voxel, in index space.
struct GradientVolume {
  std::array<std::size_t, 3> size{};
  std::vector<glm::vec3> gradients;
  template <typename T>
  static GradientVolume build(const Image<T>& volume, const TransferFunctionTable& table);
  glm::vec3 trilinear(const glm::vec3& p) const;
};

/// Min and max of the voxels each brick's samples can interpolate from.
struct BrickMinMax {
  int brickSize = 8;
  std::array<int, 3> bricks{};
  std::vector<float> minimum, maximum;
  template <typename T>
  static BrickMinMax build(const Image<T>& volume, int brickSize);
  std::size_t index(int bi, int bj, int bk) const { return std::size_t(bi + bricks[0] * (bj + bricks[1] * bk)); }
};

/// Per brick: can any sample in it have non-zero opacity under the table?
std::vector<std::uint8_t> classifyBricks(const BrickMinMax& bricks, const TransferFunctionTable& table);

} // namespace tv
