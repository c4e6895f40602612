#include "Tumor/OverlapStatistics.h"

#include <cmath>
#include <limits>

namespace tv {

const char* overlapRegionName(int code) {
  static const char* names[] = {"", "T1", "T2", "T1+T2", "PET", "T1+PET", "T2+PET", "T1+T2+PET"};
  return names[code & 7];
}

double dice(std::int64_t intersection, std::int64_t a, std::int64_t b) {
  if (a + b == 0) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * double(intersection) / double(a + b);
}

OverlapStatistics computeOverlapStatistics(const ImageU8& index) {
  // One pass: a histogram of all 64 index values answers every question below.
  std::array<std::int64_t, 64> histogram{};
  for (std::uint8_t v : index.voxels) histogram[v & 63]++;
  const Geometry& g = index.geometry;
  const double voxelMl = g.spacing.x * g.spacing.y * g.spacing.z / 1000.0;
  auto size = [&](std::int64_t voxels) { return RegionSize{voxels, double(voxels) * voxelMl}; };
  auto count = [&](auto predicate) {
    std::int64_t n = 0;
    for (int v = 0; v < 64; ++v)
      if (predicate(v)) n += histogram[std::size_t(v)];
    return n;
  };
  OverlapStatistics out;
  for (int tp = 0; tp < 2; ++tp) {
    TimePointOverlap& t = out.timePoints[std::size_t(tp)];
    auto bits = [tp](int v) { return (v >> (3 * tp)) & 7; };
    for (int code = 1; code < 8; ++code) t.regions[std::size_t(code)] = size(count([&](int v) { return bits(v) == code; }));
    for (int m = 0; m < 3; ++m) t.masks[std::size_t(m)] = size(count([&](int v) { return (bits(v) >> m) & 1; }));
    t.unionSize = size(count([&](int v) { return bits(v) != 0; }));
    auto both = [&](int a, int b) { return count([&](int v) { return ((bits(v) >> a) & 1) && ((bits(v) >> b) & 1); }); };
    t.diceT1T2 = dice(both(0, 1), t.masks[0].voxels, t.masks[1].voxels);
    t.diceT1Pet = dice(both(0, 2), t.masks[0].voxels, t.masks[2].voxels);
    t.diceT2Pet = dice(both(1, 2), t.masks[1].voxels, t.masks[2].voxels);
  }
  for (int m = 0; m < 3; ++m) {
    const std::int64_t both = count([&](int v) { return ((v >> m) & 1) && ((v >> (m + 3)) & 1); });
    out.diceBetweenTimePoints[std::size_t(m)] =
        dice(both, out.timePoints[0].masks[std::size_t(m)].voxels, out.timePoints[1].masks[std::size_t(m)].voxels);
  }
  return out;
}

} // namespace tv
