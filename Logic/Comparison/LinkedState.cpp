#include "Comparison/LinkedState.h"

#include "Comparison/OverlapTable.h"
#include "Core/Error.h"
#include "Core/NumberText.h"

#include <algorithm>
#include <cmath>

namespace tv {

namespace {

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

/// `value` within lo..hi: refused (InputError naming `subject`) or clamped; never NaN or infinite.
double ranged(double value, double lo, double hi, OutOfRange outside, const std::string& subject, const char* unit = "") {
  if (std::isfinite(value) && value >= lo && value <= hi) return value;
  if (outside == OutOfRange::Clamp && !std::isnan(value)) return std::clamp(value, lo, hi);
  throw InputError(subject, "must be within " + shortNumber(lo) + ".." + shortNumber(hi) + unit + ", not " + shortNumber(value));
}

void checkCode(int code) {
  if (code < 1 || code > 7) throw InputError("tumor comparison", "overlap region code " + std::to_string(code) + " outside 1..7");
}

/// Assigns and says whether anything changed: the part's bit, or none.
template <class T> StateParts assign(T& field, const T& value, StateParts part) {
  if (field == value) return 0;
  field = value;
  return part;
}

} // namespace

void LinkedState::checkLensRadius(double radiusMm, const std::string& subject) {
  ranged(radiusMm, kLensRadiusMinMm, kLensRadiusMaxMm, OutOfRange::Refuse, subject, " mm");
}

StateParts LinkedState::setLens(const glm::dvec3& centre, double radiusMm, OutOfRange outside) {
  if (!finite(centre)) throw InputError("lens centre", "must be a finite point (mm)");
  const double radius = ranged(radiusMm, kLensRadiusMinMm, kLensRadiusMaxMm, outside, "lens radius", " mm");
  return assign(state_.lensCentre, centre, StatePart::Lens) | assign(state_.lensRadiusMm, radius, StatePart::Lens);
}

StateParts LinkedState::setCursor(const glm::dvec3& world) {
  if (!finite(world)) throw InputError("cursor", "must be a finite point (mm)");
  return assign(state_.cursor, world, StatePart::Cursor) | assign(state_.cursorValid, true, StatePart::Cursor);
}

StateParts LinkedState::clearCursor() { return assign(state_.cursorValid, false, StatePart::Cursor); }

StateParts LinkedState::setOrbit(double azimuthDeg, double elevationDeg, OutOfRange outside) {
  if (!std::isfinite(azimuthDeg)) throw InputError("orbit", "the azimuth must be finite");
  const double elevation = ranged(elevationDeg, -kElevationLimitDeg, kElevationLimitDeg, outside, "orbit elevation", " degrees");
  return assign(state_.azimuthDeg, azimuthDeg, StatePart::Camera) | assign(state_.elevationDeg, elevation, StatePart::Camera);
}

StateParts LinkedState::setTimePoint(int timePoint) {
  if (timePoint != 0 && timePoint != 1) throw InputError("time point", "must be 0 or 1, not " + std::to_string(timePoint));
  return assign(state_.timePoint, timePoint, StatePart::TimePoint);
}

StateParts LinkedState::setOverlapMode(bool overlaps) { return assign(state_.overlapMode, overlaps, StatePart::Mode); }

StateParts LinkedState::setSelected(const std::array<bool, 8>& selected) {
  std::array<bool, 8> s = selected;
  s[0] = false; // code 0 is outside every mask
  return assign(state_.selected, s, StatePart::Selection);
}

StateParts LinkedState::toggleRegion(int code) {
  checkCode(code);
  state_.selected[std::size_t(code)] = !state_.selected[std::size_t(code)];
  return StatePart::Selection;
}

StateParts LinkedState::toggleSegment(int code) {
  if (state_.overlapMode) return toggleRegion(code);
  return setRowVisible(code, !state_.selected[std::size_t(std::clamp(code, 0, 7))]);
}

StateParts LinkedState::setRowVisible(int code, bool visible) {
  const std::array<bool, 8> before = state_.selected;
  tv::setRowVisible(state_, code, visible);
  return before == state_.selected ? 0u : StateParts(StatePart::Selection);
}

StateParts LinkedState::setOpacity(int code, double opacity, OutOfRange outside) {
  checkCode(code);
  return assign(state_.opacity[std::size_t(code)], ranged(opacity, 0, 1, outside, "opacity"), StatePart::Selection);
}

StateParts LinkedState::setShowAxialPlane(bool show) { return assign(state_.showAxialPlane, show, StatePart::AxialPlane); }

StateParts LinkedState::setBackground(SliceBackground background) {
  if (int(background) < 0 || int(background) > 3) throw InputError("2D views", "unknown background");
  return assign(state_.background, background, StatePart::SliceDisplay);
}

StateParts LinkedState::setMaskOpacity(double opacity, OutOfRange outside) {
  return assign(state_.maskOpacity, ranged(opacity, 0, 1, outside, "mask opacity"), StatePart::SliceDisplay);
}

StateParts LinkedState::setFusionOpacity(double opacity, OutOfRange outside) {
  return assign(state_.fusionOpacity, ranged(opacity, 0, 1, outside, "PET opacity"), StatePart::SliceDisplay);
}

StateParts LinkedState::setMaskContours(bool contours) { return assign(state_.maskContours, contours, StatePart::SliceDisplay); }

StateParts LinkedState::setNearestBackground(bool nearest) { return assign(state_.nearestBackground, nearest, StatePart::SliceDisplay); }

StateParts LinkedState::setChangeOutlines(bool on) { return assign(state_.changeOutlines, on, StatePart::SliceDisplay); }

StateParts LinkedState::setChange(int mask, int from, int to) {
  if (mask != 1 && mask != 2 && mask != 4) throw InputError("change closeup", "the mask is 1 (T1), 2 (T2) or 4 (PET), not " + std::to_string(mask));
  if ((from != 0 && from != 1) || (to != 0 && to != 1) || from == to)
    throw InputError("change closeup", "needs two different time points 0 and 1, not " + std::to_string(from) + " and " + std::to_string(to));
  return assign(state_.changeMask, mask, StatePart::ChangeSelection) | assign(state_.changeFrom, from, StatePart::ChangeSelection) |
         assign(state_.changeTo, to, StatePart::ChangeSelection);
}

StateParts LinkedState::setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton, OutOfRange outside) {
  const double e = ranged(exaggeration, kExaggerationMin, kExaggerationMax, outside, "height-map exaggeration");
  return assign(state_.changeArrows, arrows, StatePart::ChangeSelection) | assign(state_.changeHeightMap, heightMap, StatePart::ChangeSelection) |
         assign(state_.changeExaggeration, e, StatePart::ChangeSelection) | assign(state_.changeSkeleton, skeleton, StatePart::ChangeSelection);
}

StateParts LinkedState::setContextTf(const TransferFunction& tf) {
  state_.contextTf = tf; // no equality on TFs: an edit always counts
  return StatePart::ContextDisplay;
}

StateParts LinkedState::dependencies(ComparisonView view) const {
  using namespace StatePart;
  const ComparisonState& s = state_;
  switch (view) {
  case ComparisonView::Context:
    return Study | TimePoint | Camera | ContextDisplay | (s.clipMode == ContextClipMode::InFrontOfLens ? StateParts(Lens) : 0u);
  case ComparisonView::Closeup:
    return Study | TimePoint | Selection | Mode | Lens | Camera | AxialPlane | (s.showAxialPlane ? StateParts(Cursor | SliceDisplay) : 0u);
  case ComparisonView::Ellipsoids: return Study | TimePoint | Selection | Lens | Camera;
  case ComparisonView::Change: return Study | Lens | Camera | ChangeSelection;
  case ComparisonView::Slices: return Study | TimePoint | Cursor | Lens | SliceDisplay | (s.changeOutlines ? StateParts(ChangeSelection) : 0u);
  case ComparisonView::Ring: return Study | TimePoint | Selection | Mode | Lens;
  case ComparisonView::Table: return Study | TimePoint | Selection | Mode;
  }
  return All;
}

} // namespace tv
