#pragma once
/// Geometry of the overlap ring diagram (thesis figure 7.5). In overlap mode: around a centre
/// disc (all three masks), one sector per remaining region in the order T1, T1+T2, T2,
/// T2+PET, PET, T1+PET (each pair between its two singles); a sector's angle is proportional
/// to its region's size; a single region has one band in its mask's colour, a pair two bands
/// stacked outward. Every band of every sector has the same width in r^2, and the disc's
/// area counts a third for each mask, so each mask's coloured area is proportional to the
/// mask's size. In mask mode: one sector per mask, angle proportional to its size.
/// Labels name every non-empty segment (region and its share of the union) so the ring
/// reads without hovering; stippled separators (thesis figure 7.5) mark the border between
/// two segments where the same mask's colour continues across it.
#include "Tumor/OverlapStatistics.h"

#include <optional>
#include <string>
#include <vector>

namespace tv {

struct RingBand {
  int code = 0;          ///< overlap region code (1..7), or the mask bit in mask mode (1, 2, 4)
  int mask = 0;          ///< 1, 2 or 4: whose colour this band (or disc) shows; 7 for the disc
  double startRad = 0, endRad = 0; ///< counter-clockwise from +x; the disc spans 0..2 pi
  double innerRadius = 0, outerRadius = 0;
  double area() const { return 0.5 * (endRad - startRad) * (outerRadius * outerRadius - innerRadius * innerRadius); }
};

struct RingLabel {
  int code = 0;            ///< the segment's region code (mask bit in mask mode; 7: the disc)
  double x = 0, y = 0;     ///< a point of the segment the label belongs to
  double textX = 0, textY = 0; ///< where its text goes: outside the ring on the segment's mid-angle (the disc: its centre)
  std::string text;        ///< e.g. "T1+T2 12%": the region and its share of the union (of the masks' sum in mask mode)
};

struct RingSeparator {
  int mask = 0;        ///< whose colour continues across the border
  double angleRad = 0; ///< the border between two sectors
  double innerRadius = 0, outerRadius = 0;
};

struct RingDiagram {
  std::vector<RingBand> bands;
  std::vector<RingLabel> labels;         ///< one per non-empty segment
  std::vector<RingSeparator> separators; ///< drawn stippled
  double radius = 1;
  /// The region code under a point (centre at 0, y up), or nothing.
  std::optional<int> codeAt(double x, double y) const;

  static RingDiagram overlaps(const TimePointOverlap& statistics, double radius);
  static RingDiagram masks(const TimePointOverlap& statistics, double radius);
};

} // namespace tv
