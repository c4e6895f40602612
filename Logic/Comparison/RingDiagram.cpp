#include "Comparison/RingDiagram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tv {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kLabelRadius = 1.14; ///< label text outside the ring, in ring radii

std::string percentText(const std::string& name, double share) {
  const double percent = 100.0 * share;
  char number[32];
  std::snprintf(number, sizeof number, percent > 0 && percent < 1 ? "%.1f%%" : "%.0f%%", percent);
  return name + " " + number;
}

/// One label per sector (its bands share the code), at the sector's mid-angle.
void addSectorLabels(RingDiagram& d) {
  for (std::size_t i = 0; i < d.bands.size(); ++i) {
    const RingBand& b = d.bands[i];
    if (b.code == 7) continue;
    if (i > 0 && d.bands[i - 1].code == b.code) continue; // the sector's outer bands
    double outer = b.outerRadius;
    for (std::size_t j = i; j < d.bands.size() && d.bands[j].code == b.code; ++j) outer = d.bands[j].outerRadius;
    const double mid = 0.5 * (b.startRad + b.endRad), r = 0.5 * (b.innerRadius + outer);
    RingLabel label;
    label.code = b.code;
    label.x = r * std::cos(mid);
    label.y = r * std::sin(mid);
    label.textX = kLabelRadius * d.radius * std::cos(mid);
    label.textY = kLabelRadius * d.radius * std::sin(mid);
    d.labels.push_back(label);
  }
}
} // namespace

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
  addSectorLabels(d);
  for (RingLabel& label : d.labels) label.text = percentText(overlapRegionName(label.code), double(s.regions[std::size_t(label.code)].voxels) / (around + triple));
  if (triple > 0) d.labels.push_back({7, 0.0, 0.0, 0.0, 0.0, percentText(overlapRegionName(7), triple / (around + triple))});
  // Stippled borders: where one sector ends and the next begins, each mask both sectors
  // contain whose bands meet there over a radial stretch.
  std::vector<std::size_t> firsts; // first band of each sector on the ring
  for (std::size_t i = 0; i < d.bands.size(); ++i)
    if (d.bands[i].code != 7 && (i == 0 || d.bands[i - 1].code != d.bands[i].code)) firsts.push_back(i);
  auto bandOf = [&](std::size_t sector, int mask) -> const RingBand* {
    for (std::size_t i = firsts[sector]; i < d.bands.size() && d.bands[i].code == d.bands[firsts[sector]].code; ++i)
      if (d.bands[i].mask == mask) return &d.bands[i];
    return nullptr;
  };
  for (std::size_t k = 0; firsts.size() > 1 && k < firsts.size(); ++k) {
    const std::size_t next = (k + 1) % firsts.size();
    for (int mask : {1, 2, 4}) {
      const RingBand *a = bandOf(k, mask), *b = bandOf(next, mask);
      if (!a || !b) continue;
      const double inner = std::max(a->innerRadius, b->innerRadius), outer = std::min(a->outerRadius, b->outerRadius);
      if (outer > inner) d.separators.push_back({mask, a->endRad < kTwoPi - 1e-12 ? a->endRad : 0.0, inner, outer});
    }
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
  addSectorLabels(d);
  for (RingLabel& label : d.labels) {
    const int m = label.code == 1 ? 0 : label.code == 2 ? 1 : 2;
    label.text = percentText(overlapRegionName(label.code), double(s.masks[std::size_t(m)].voxels) / total);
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
