#pragma once
/// 26-connected components of a binary mask (ITK), largest first.
#include "Core/Image.h"
#include "Core/VoxelBox.h"

#include <array>
#include <vector>

namespace tv {

struct Component {
  std::vector<std::array<int, 3>> voxels; ///< voxel indices (i, j, k)
};

/// Components of the voxels where mask != 0.
std::vector<Component> connectedComponents(const ImageU8& mask);

/// The part of `image` inside `box`, with its geometry (origin moved), so world positions
/// of its voxels are unchanged.
ImageU8 crop(const ImageU8& image, const VoxelBox& box);
/// Writes `part` (cropped by `box`) back into `image`.
void paste(ImageU8& image, const ImageU8& part, const VoxelBox& box);

} // namespace tv
