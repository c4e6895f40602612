#pragma once
/// The SH volume's visibility rays, eight directions at a time (AVX2 gathers, chosen at run
/// time): per ray, the optical depth summed over its steps until it leaves the volume or the
/// depth reaches `stopDepth` - the same steps, cells and blends as ShVolume's scalar march
/// (the sums differ from it only by fused multiply-adds). Float volumes only.
#include <cstddef>
#include <cstdint>

namespace tv {

struct VisibilityRays {
  const float* voxels = nullptr;
  int nx = 0, ny = 0, nz = 0;               ///< at most 2^31 voxels
  const std::uint64_t* cellBits = nullptr;   ///< CellOccupancy's bits (required)
  const float* directions = nullptr;         ///< x, y, z per direction, index units per mm
  int directionCount = 0;
  const float* stepMiddles = nullptr;        ///< mm along the ray
  const float* stepLengths = nullptr;        ///< mm
  int stepCount = 0;
  float stopDepth = 0;
  // The TF's optical depth per mm (OpticalDepthTable's entries and blend).
  const float* sigma = nullptr;
  float lo = 0, scale = 1, last = 0;
  int lastLow = 0, next = 1;

  /// Whether this machine runs the eight-wide march.
  static bool available();
  /// Optical depth of every direction's ray from index point p into depth[directionCount].
  void march(float px, float py, float pz, float* depth) const;
};

} // namespace tv
