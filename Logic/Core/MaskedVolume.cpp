#include "Core/MaskedVolume.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>

namespace tv {

ImageF maskedVolume(const ImageF& volume, const ImageU8& mask, const std::string& maskSource) {
  const Geometry &a = volume.geometry, &b = mask.geometry;
  const double tolerance = 1e-3 * std::min({a.spacing.x, a.spacing.y, a.spacing.z});
  bool same = a.size == b.size && glm::length(a.spacing - b.spacing) <= tolerance && glm::length(a.origin - b.origin) <= tolerance;
  for (int c = 0; c < 3 && same; ++c) same = glm::length(a.direction[c] - b.direction[c]) <= 1e-4;
  if (!same) throw InputError(maskSource, "not on the volume's grid (size, spacing, origin and direction must match)");
  if (std::none_of(mask.voxels.begin(), mask.voxels.end(), [](std::uint8_t v) { return v != 0; }))
    throw InputError(maskSource, "the mask is empty");
  // The volume's minimum, or 0 when all of it lies above (a TF's air): below every tissue.
  float lowest = 0.f;
  for (float v : volume.voxels)
    if (std::isfinite(v)) lowest = std::min(lowest, v);
  ImageF out = volume;
  for (std::size_t n = 0; n < out.voxels.size(); ++n)
    if (!mask.voxels[n]) out.voxels[n] = lowest;
  return out;
}

} // namespace tv
