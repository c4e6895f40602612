#include "Core/VoxelBox.h"

#include <algorithm>

namespace tv {

namespace {

/// The box of the voxels n (linear index) where set(n), unclipped and without margin.
template <typename Set>
VoxelBox boxWhere(const Geometry& g, Set set) {
  VoxelBox box;
  box.lo = {int(g.size[0]), int(g.size[1]), int(g.size[2])};
  std::size_t n = 0;
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i, ++n)
        if (set(n)) {
          const int p[3] = {int(i), int(j), int(k)};
          for (std::size_t a = 0; a < 3; ++a) box.lo[a] = std::min(box.lo[a], p[a]), box.hi[a] = std::max(box.hi[a], p[a]);
        }
  return box.hi[0] < 0 ? VoxelBox{} : box;
}

} // namespace

VoxelBox boundingBox(const ImageU8& mask, int margin, const ImageU8* second) {
  VoxelBox box = boxWhere(mask.geometry, [&](std::size_t n) { return mask.voxels[n] || (second && second->voxels[n]); });
  if (box.empty()) return box;
  for (std::size_t a = 0; a < 3; ++a) {
    box.lo[a] = std::max(0, box.lo[a] - margin);
    box.hi[a] = std::min(int(mask.geometry.size[a]) - 1, box.hi[a] + margin);
  }
  return box;
}

VoxelBox boundingBoxOf(const ImageU8& index, std::uint8_t bits) {
  return boxWhere(index.geometry, [&](std::size_t n) { return (index.voxels[n] & bits) != 0; });
}

} // namespace tv
