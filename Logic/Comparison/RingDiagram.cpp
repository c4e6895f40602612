#include "Comparison/RingDiagram.h"

#include <cmath>

namespace tv {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}

RingDiagram RingDiagram::overlaps(const TimePointOverlap& s, double radius) {
  RingDiagram d;
  d.radius = radius;
  const int order[] = {1, 3, 2, 6, 4, 5};
  double around = 0; // sum of the sizes on the ring
  for (int code : order) around += double(s.regions[std::size_t(code)].voxels);
  const double triple = double(s.regions[7].voxels);
  if (around + triple <= 0) return d;
  // Area per voxel k: the ring's band width in r^2 is D = k around / pi, the disc's r^2 is
  // 3 k triple / pi, and the outermost radius r0^2 + 2 D = radius^2.
  const double k = 3.14159265358979323846 * radius * radius / (3.0 * triple + 2.0 * around);
  const double disc2 = 3.0 * k * triple / 3.14159265358979323846, band2 = k * around / 3.14159265358979323846;
  if (triple > 0) d.bands.push_back({7, 7, 0.0, kTwoPi, 0.0, std::sqrt(disc2)});
  double angle = 0;
  for (int code : order) {
    const double size = double(s.regions[std::size_t(code)].voxels);
    if (size <= 0) continue;
    const double end = angle + kTwoPi * size / std::max(around, 1.0);
    double inner2 = disc2;
    for (int mask : {1, 2, 4}) {
      if (!(code & mask)) continue;
      d.bands.push_back({code, mask, angle, end, std::sqrt(inner2), std::sqrt(inner2 + band2)});
      inner2 += band2;
    }
    angle = end;
  }
  return d;
}

RingDiagram RingDiagram::masks(const TimePointOverlap& s, double radius) {
  RingDiagram d;
  d.radius = radius;
  double total = 0;
  for (const RegionSize& m : s.masks) total += double(m.voxels);
  if (total <= 0) return d;
  double angle = 0;
  for (int m = 0; m < 3; ++m) {
    const double size = double(s.masks[std::size_t(m)].voxels);
    if (size <= 0) continue;
    const double end = angle + kTwoPi * size / total;
    d.bands.push_back({1 << m, 1 << m, angle, end, 0.5 * radius, radius});
    angle = end;
  }
  return d;
}

std::optional<int> RingDiagram::codeAt(double x, double y) const {
  const double r = std::hypot(x, y);
  double a = std::atan2(y, x);
  if (a < 0) a += kTwoPi;
  for (const RingBand& b : bands)
    if (r >= b.innerRadius && r <= b.outerRadius && a >= b.startRad && a <= b.endRad) return b.code;
  return std::nullopt;
}

} // namespace tv
