#include "Tumor/IndexRegions.h"

#include "Core/Error.h"
#include "Tumor/OverlapStatistics.h"

#include <algorithm>

namespace tv {

std::vector<IndexRegion> indexRegions() {
  std::vector<IndexRegion> regions;
  const char* masks[3] = {"T1", "T2", "PET"};
  for (int tp = 0; tp < 2; ++tp) {
    const std::string suffix = tp == 0 ? "" : "-2";
    for (int m = 0; m < 3; ++m) {
      const int bit = m + 3 * tp;
      regions.push_back({masks[m] + suffix, [bit](std::uint8_t v) { return (v >> bit) & 1; }});
    }
    for (int code : {3, 5, 6, 7})
      regions.push_back({overlapRegionName(code) + suffix, [code, tp](std::uint8_t v) { return ((v >> (3 * tp)) & 7) == code; }});
  }
  return regions;
}

IndexRegion indexRegion(const std::string& name) {
  const std::vector<IndexRegion> regions = indexRegions();
  auto it = std::find_if(regions.begin(), regions.end(), [&](const IndexRegion& r) { return r.name == name; });
  if (it == regions.end()) throw InputError(name, "unknown region (see tumorvis ellipsoids --help)");
  return *it;
}

ImageU8 regionMask(const ImageU8& index, const IndexRegion& region) {
  ImageU8 binary(index.geometry, 0);
  for (std::size_t n = 0; n < index.voxels.size(); ++n) binary.voxels[n] = region.inside(index.voxels[n]) ? 1 : 0;
  return binary;
}

} // namespace tv
