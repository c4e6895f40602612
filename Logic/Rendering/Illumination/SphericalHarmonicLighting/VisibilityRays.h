#pragma once
/// The SH volume's visibility rays, eight directions at a time (AVX2 gathers, chosen at run
/// time): per ray, the optical depth summed over its steps until it leaves the volume or the
/// depth reaches `stopDepth` - the same steps, cells and blends as ShVolume's scalar march
/// (the sums differ from it only by fused multiply-adds). Float volumes only.
#include <cstddef>
#include <cstdint>
#include <vector>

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

  bool pairGathers = true; ///< the AVX-512 form where it runs (false: the AVX2 gathers; a test compares them)

  /// Whether this machine runs the eight-wide march.
  static bool available();
  /// Whether it runs the AVX-512 form (pairs of neighbours per gather element), which
  /// `march` takes when nx > 1 and next == 1 (sigma[e + 1] is then read for every e <= lastLow).
  static bool wideAvailable();
  /// Optical depth of every direction's ray from index point p into depth[directionCount].
  void march(float px, float py, float pz, float* depth) const;
};

/// The same rays from eight grid points at once, the points on voxels `spacing` voxels apart
/// along x (spacing 1..4: the grid's default 0.25 is 4), one direction and step for all
/// eight: their cells differ only by `spacing` in x and share the trilinear weights, so a
/// step's corners are two 16-float loads per corner row and one permute (no gather), and its
/// cell bits one 64-bit word. The weights and cell offsets are tabulated per (direction,
/// step), the steps inside the volume per direction, axis and start coordinate. AVX-512
/// (F, VL, DQ) and BMI2, chosen at run time.
/// Profile that led here (perf, tv_slice_model_benchmark Build/spherical_harmonics): the
/// march's time was its gathers, ~14 cycles each here even with an empty mask (a scalar
/// march from tabulated steps took as long: ~40 instructions a sample).
struct RowRays {
  RowRays(const VisibilityRays& rays, int spacing);
  /// Whether this machine runs it, for this spacing (and volume: nx > 1).
  static bool available(int spacing);
  /// The largest start coordinate on axis a (0 x, 1 y, 2 z): n - 1 (the upper face) when no
  /// direction is parallel to that face, else n - 2 (along the face the march clamps the
  /// cell, which a fixed offset cannot).
  int lastStart(int axis) const { return lastStart_[axis]; }
  /// Optical depth of every direction's ray from voxel (i + spacing l, j, k) into
  /// depth[l * directionCount + d], for each lane l < 8 whose bit is set in `lanes`. Each
  /// such point must have i + spacing l <= lastStart(0), j <= lastStart(1), k <= lastStart(2);
  /// the sums are VisibilityRays::march's within the rounding of the weights.
  void march(int i, int j, int k, unsigned lanes, float* depth) const;

private:
  struct Step {
    std::int32_t offset; ///< from the point's voxel to the step's cell (lowest corner)
    float fx, fy, fz, length;
  };
  VisibilityRays r_;
  int spacing_ = 1;
  int lastStart_[3] = {0, 0, 0};
  std::vector<Step> steps_;           ///< [direction * stepCount + step]
  std::vector<std::uint16_t> inside_; ///< steps inside the volume: per direction, x, then y, then z start coordinate
};

/// A grid point's SH coefficients: c[b] += sum over directions d of exp(-depth[d]) weight
/// basis[d coefficients + b] (coefficients <= 16). AVX-512 where it runs (a polynomial exp
/// of ~2e-7 relative error, Cephes' expf; one 16-float row per direction), else scalar.
/// Profile: the scalar projection with std::exp was ~35 ms CPU of the SH build (perf).
void projectVisibility(const float* depth, int directionCount, const float* basis, int coefficients, float weight, float* c);

} // namespace tv
