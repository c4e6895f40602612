#pragma once
/// The named regions of a tumor index that `tumorvis ellipsoids` and the Python module's
/// TumorIndex.ellipsoids()/components() select: each mask ("T1", "T2", "PET", and "T1-2",
/// "T2-2", "PET-2" at time point 2) and each exclusive overlap region of more than one mask
/// ("T1+T2", "T1+PET", "T2+PET", "T1+T2+PET", and the same with "-2").
#include "Core/Image.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tv {

struct IndexRegion {
  std::string name;
  std::function<bool(std::uint8_t)> inside; ///< of an index voxel
};

/// In the order above: the masks, then the overlaps, time point 1 first.
std::vector<IndexRegion> indexRegions();
/// The region called `name`; throws InputError naming it when there is none.
IndexRegion indexRegion(const std::string& name);
/// 1 where the region holds, 0 elsewhere, on the index's grid.
ImageU8 regionMask(const ImageU8& index, const IndexRegion& region);

} // namespace tv
