#pragma once
/// Overlap statistics of a tumor index per time point: the seven exclusive regions
/// ("T1", "T2", "PET", "T1+T2", "T1+PET", "T2+PET", "T1+T2+PET") in voxels and mL, each
/// mask's total, the union, Dice between masks, and Dice of each mask between time points.
/// Dice of two empty masks is undefined (NaN, null in JSON).
#include "Core/Image.h"

#include <array>
#include <cstdint>

namespace tv {

/// Region name by its 3-bit code (bit 0 T1, bit 1 T2, bit 2 PET), "" for 0.
const char* overlapRegionName(int code);

struct RegionSize {
  std::int64_t voxels = 0;
  double ml = 0;
};

struct TimePointOverlap {
  std::array<RegionSize, 8> regions{}; ///< by code 1..7 (0 unused)
  std::array<RegionSize, 3> masks{};   ///< T1, T2, PET totals
  RegionSize unionSize;
  double diceT1T2 = 0, diceT1Pet = 0, diceT2Pet = 0;
};

struct OverlapStatistics {
  std::array<TimePointOverlap, 2> timePoints;
  std::array<double, 3> diceBetweenTimePoints{}; ///< T1, T2, PET
};

OverlapStatistics computeOverlapStatistics(const ImageU8& index);

/// 2|A∩B| / (|A| + |B|), NaN when both are empty.
double dice(std::int64_t intersection, std::int64_t a, std::int64_t b);

} // namespace tv
