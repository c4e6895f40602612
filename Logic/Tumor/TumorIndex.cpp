#include "Tumor/TumorIndex.h"

#include "Core/Error.h"
#include "Core/Resampling.h"

#include <sstream>

namespace tv {

ImageU8 buildTumorIndex(const Geometry& reference, const std::array<std::optional<TumorIndexMask>, kTumorIndexBits>& masks) {
  ImageU8 index(reference, 0);
  for (int bit = 0; bit < kTumorIndexBits; ++bit) {
    if (!masks[std::size_t(bit)]) continue;
    const ImageU8 resampled = resampleNearest(masks[std::size_t(bit)]->mask, reference, masks[std::size_t(bit)]->referenceToMask);
    const std::uint8_t value = std::uint8_t(1u << bit);
    for (std::size_t n = 0; n < index.voxels.size(); ++n)
      if (resampled.voxels[n] != 0) index.voxels[n] |= value;
  }
  return index;
}

void checkMaskMatchesImage(const Geometry& mask, const Geometry& image, const std::string& maskPath, double toleranceMm) {
  auto describeSize = [](const Geometry& g) {
    std::ostringstream s;
    s << g.size[0] << "x" << g.size[1] << "x" << g.size[2];
    return s.str();
  };
  if (mask.size != image.size)
    throw InputError(maskPath, "mask grid " + describeSize(mask) + " does not match its image grid " + describeSize(image));
  // Compare where the two grids put their corners: this folds origin, spacing and
  // direction into one physical distance.
  double worst = 0;
  const auto maskCorners = mask.cornerCentres(), imageCorners = image.cornerCentres(); // same size, checked above
  for (std::size_t c = 0; c < 8; ++c) worst = std::max(worst, glm::length(maskCorners[c] - imageCorners[c]));
  if (worst > toleranceMm) {
    std::ostringstream s;
    s << "mask grid is " << worst << " mm away from its image grid (tolerance " << toleranceMm << " mm)";
    throw InputError(maskPath, s.str());
  }
}

} // namespace tv
