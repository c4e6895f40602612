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

} // namespace tv
