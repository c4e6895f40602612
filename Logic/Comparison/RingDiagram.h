#pragma once
/// Geometry of the overlap ring diagram (thesis figure 7.5). In overlap mode: around a centre
/// disc (all three masks), one sector per remaining region in the order T1, T1+T2, T2,
/// T2+PET, PET, T1+PET (each pair between its two singles); a sector's angle is proportional
/// to its region's size; a single region has one band in its mask's colour, a pair two bands
/// stacked outward. Every band of every sector has the same width in r^2, and the disc's
/// area counts a third for each mask, so each mask's coloured area is proportional to the
/// mask's size. In mask mode: one sector per mask, angle proportional to its size.
#include "Tumor/OverlapStatistics.h"

#include <optional>
#include <vector>

namespace tv {

struct RingBand {
  int code = 0;          ///< overlap region code (1..7), or the mask bit in mask mode (1, 2, 4)
  int mask = 0;          ///< 1, 2 or 4: whose colour this band (or disc) shows; 7 for the disc
  double startRad = 0, endRad = 0; ///< counter-clockwise from +x; the disc spans 0..2 pi
  double innerRadius = 0, outerRadius = 0;
  double area() const { return 0.5 * (endRad - startRad) * (outerRadius * outerRadius - innerRadius * innerRadius); }
};

struct RingDiagram {
  std::vector<RingBand> bands;
  double radius = 1;
  /// The region code under a point (centre at 0, y up), or nothing.
  std::optional<int> codeAt(double x, double y) const;

  static RingDiagram overlaps(const TimePointOverlap& statistics, double radius);
  static RingDiagram masks(const TimePointOverlap& statistics, double radius);
};

} // namespace tv
