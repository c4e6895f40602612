#pragma once
/// The tumor index: one uint8 voxel in reference space holds the T1, T2 and PET masks of
/// two time points as bits (DESIGN.md: bit 0 T1, 1 T2, 2 PET at time point 1; bits 3-5 the
/// same at time point 2). Masks are resampled into the reference grid with nearest
/// neighbour through their reference -> mask transforms. Any mask may be missing or empty.
#include "Core/Image.h"
#include "Core/RigidTransform.h"

#include <array>
#include <optional>
#include <string>

namespace tv {

constexpr int kTumorIndexBits = 6;
/// Bit of a mask: kind 0 T1, 1 T2, 2 PET; timePoint 0 or 1.
constexpr int tumorIndexBit(int kind, int timePoint) { return kind + 3 * timePoint; }

struct TumorIndexMask {
  ImageU8 mask;                  ///< non-zero = inside
  RigidTransform referenceToMask; ///< fixed (reference) -> moving (mask) points
};

/// masks[bit]: the mask for that bit, or nothing.
ImageU8 buildTumorIndex(const Geometry& reference, const std::array<std::optional<TumorIndexMask>, kTumorIndexBits>& masks);

/// Refuses (InputError naming maskPath) a mask whose grid differs from its image's grid by
/// more than `toleranceMm` at any corner of the grid, or in size.
void checkMaskMatchesImage(const Geometry& mask, const Geometry& image, const std::string& maskPath,
                           double toleranceMm = 0.01);

} // namespace tv
