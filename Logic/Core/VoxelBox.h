#pragma once
/// An index box [lo, hi] (inclusive) on a voxel grid, and the boxes around set voxels: the
/// one box type of Tumor (crop before labelling) and Comparison (the tumor's box in the views).
#include "Core/Image.h"

#include <array>
#include <cstdint>

namespace tv {

struct VoxelBox {
  std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};
  bool empty() const { return lo[0] > hi[0]; }
};

/// Box of the non-zero voxels of `mask` or of `second` (same grid), grown by `margin` and
/// clipped to the grid; empty when nothing is set.
VoxelBox boundingBox(const ImageU8& mask, int margin = 0, const ImageU8* second = nullptr);
/// Box of the voxels of `index` with any of `bits` set (a tumor index's masks); empty when none.
VoxelBox boundingBoxOf(const ImageU8& index, std::uint8_t bits);

} // namespace tv
