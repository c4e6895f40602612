#pragma once
/// 26-connected components of a binary mask (ITK), largest first.
#include "Core/Image.h"

#include <array>
#include <vector>

namespace tv {

struct Component {
  std::vector<std::array<int, 3>> voxels; ///< voxel indices (i, j, k)
};

/// Components of the voxels where mask != 0.
std::vector<Component> connectedComponents(const ImageU8& mask);

/// Index box [lo, hi] of the set voxels of one or two masks on one grid, grown by `margin`
/// and clipped to the grid; empty (lo > hi) when nothing is set.
struct VoxelBox {
  std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};
  bool empty() const { return lo[0] > hi[0]; }
};
VoxelBox boundingBox(const ImageU8& mask, int margin, const ImageU8* second = nullptr);
/// The part of `image` inside `box`, with its geometry (origin moved), so world positions
/// of its voxels are unchanged.
ImageU8 crop(const ImageU8& image, const VoxelBox& box);
/// Writes `part` (cropped by `box`) back into `image`.
void paste(ImageU8& image, const ImageU8& part, const VoxelBox& box);

} // namespace tv
