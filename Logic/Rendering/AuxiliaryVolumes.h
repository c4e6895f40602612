#pragma once
/// Auxiliary structures the ray caster may use, each built by the effect graph only when a
/// requested effect needs it.
#include "Core/Image.h"
#include "Rendering/TransferFunction.h"
#include "Rendering/VolumeSampler.h"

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

/// Which brick a sample falls in and whether that brick can be skipped, for every pass
/// that samples the volume (ray casting, slicing, light propagation).
struct BrickLookup {
  const BrickMinMax* bricks = nullptr;
  const std::vector<std::uint8_t>* classes = nullptr; ///< null: nothing is skipped
  int shift = -1; ///< log2 of the brick size when it is a power of two

  BrickLookup(const BrickMinMax* b, const std::vector<std::uint8_t>* c) : bricks(b), classes(b ? c : nullptr) {
    for (int s = 0; b && s < 16; ++s)
      if (b->brickSize == (1 << s)) shift = s;
  }
  /// Brick indices of an index-space point inside the box.
  glm::ivec3 brickOf(const glm::vec3& q) const {
    auto one = [&](float c, int count) { return std::min(shift >= 0 ? int(c) >> shift : int(c) / bricks->brickSize, count - 1); };
    return {one(q.x, bricks->bricks[0]), one(q.y, bricks->bricks[1]), one(q.z, bricks->bricks[2])};
  }
  bool emptyBrick(const glm::ivec3& b) const { return classes && !(*classes)[bricks->index(b.x, b.y, b.z)]; }
  bool empty(const glm::vec3& q) const { return classes && emptyBrick(brickOf(q)); }
};

/// Opacity gradient (index space) at p from six TF-classified samples, when no gradient
/// volume is cached.
template <typename T>
glm::vec3 opacityGradient(const VolumeSampler<T>& s, const TransferFunctionTable& t, const glm::vec3& p, Interpolation mode) {
  auto alpha = [&](float dx, float dy, float dz) { return t.lookup(s.sample(p + glm::vec3(dx, dy, dz), mode)).a; };
  return 0.5f * glm::vec3(alpha(1, 0, 0) - alpha(-1, 0, 0), alpha(0, 1, 0) - alpha(0, -1, 0), alpha(0, 0, 1) - alpha(0, 0, -1));
}

} // namespace tv
