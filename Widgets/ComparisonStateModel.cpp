#include "ComparisonStateModel.h"

#include "Core/Error.h"

#include <algorithm>

namespace tv {

void ComparisonStateModel::toggleRegion(int code) {
  module_.toggleRegion(code);
  emit selectionChanged();
}

void ComparisonStateModel::setRowVisible(int code, bool visible) {
  module_.setRowVisible(code, visible);
  emit selectionChanged();
}

void ComparisonStateModel::setOpacity(int code, double opacity) {
  module_.setOpacity(code, std::clamp(opacity, 0.0, 1.0));
  emit selectionChanged();
}

void ComparisonStateModel::setLens(const glm::dvec3& centre, double radiusMm) {
  module_.setLens(centre, std::max(radiusMm, 1.0));
  emit lensChanged();
}

void ComparisonStateModel::setCursor(const glm::dvec3& world) {
  module_.state().cursor = world;
  module_.state().cursorValid = true;
  emit cursorChanged();
}

void ComparisonStateModel::setOrbit(double azimuthDeg, double elevationDeg) {
  module_.state().azimuthDeg = azimuthDeg;
  module_.state().elevationDeg = std::clamp(elevationDeg, -89.0, 89.0);
  emit cameraChanged();
}

void ComparisonStateModel::setOverlapMode(bool overlaps) {
  module_.state().overlapMode = overlaps;
  emit modeChanged();
  emit selectionChanged(); // the closeup draws regions or masks: what it shows changed too
}

void ComparisonStateModel::setShowAxialPlane(bool show) {
  module_.state().showAxialPlane = show;
  emit planeChanged();
}

void ComparisonStateModel::setWindow(double lo, double hi) {
  module_.setWindow(lo, std::max(hi, lo + 1e-6));
  emit windowChanged();
}

bool ComparisonStateModel::applyWindowPreset(const std::string& name, std::string* why) {
  try {
    module_.applyWindowPreset(name);
  } catch (const InputError& e) {
    if (why) *why = e.what();
    return false;
  }
  emit windowChanged();
  return true;
}

void ComparisonStateModel::setFusionWindow(double lo, double hi) {
  module_.setWindow(SeriesPet, ValueWindow{lo, std::max(hi, lo + 1e-6)});
  emit windowChanged();
}

void ComparisonStateModel::setBackground(SliceBackground background) {
  module_.state().background = background;
  emit windowChanged();
}

void ComparisonStateModel::setMaskOpacity(double opacity) {
  module_.state().maskOpacity = std::clamp(opacity, 0.0, 1.0);
  emit windowChanged();
}

void ComparisonStateModel::setMaskContours(bool contours) {
  module_.state().maskContours = contours;
  emit windowChanged();
}

void ComparisonStateModel::setFusionOpacity(double opacity) {
  module_.state().fusionOpacity = std::clamp(opacity, 0.0, 1.0);
  emit windowChanged();
}

void ComparisonStateModel::setNearestBackground(bool nearest) {
  module_.state().nearestBackground = nearest;
  emit windowChanged();
}

void ComparisonStateModel::setChangeOutlines(bool on) {
  module_.state().changeOutlines = on;
  emit windowChanged();
}

void ComparisonStateModel::setContextTf(const TransferFunction& tf) {
  module_.state().contextTf = tf;
  emit contextChanged();
}

void ComparisonStateModel::setContextInBrain(bool inBrain) {
  module_.state().contextInBrain = inBrain && module_.hasBrainMask();
  emit contextChanged();
}

void ComparisonStateModel::setContextClip(int mode) {
  if (!module_.loaded()) return;
  clipMode_ = std::clamp(mode, 0, 5);
  module_.state().clipInFrontOfLens = clipMode_ == 1;
  static const int axis[6] = {-1, -1, 2, 0, 1, 0}, sign[6] = {0, 0, 1, 1, -1, -1};
  module_.clipHalf(axis[clipMode_], sign[clipMode_]);
  emit contextChanged();
}

void ComparisonStateModel::setTimePoint(int timePoint) {
  module_.state().timePoint = std::clamp(timePoint, 0, 1);
  emit studyChanged();
}

void ComparisonStateModel::setChange(int mask, int from, int to) {
  ComparisonState& s = module_.state();
  s.changeMask = mask == 2 || mask == 4 ? mask : 1;
  s.changeFrom = std::clamp(from, 0, 1);
  s.changeTo = to == s.changeFrom ? 1 - s.changeFrom : std::clamp(to, 0, 1);
  emit changeChanged();
  if (s.changeOutlines) emit windowChanged(); // the 2D views draw the chosen mask's outlines
}

void ComparisonStateModel::setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton) {
  ComparisonState& s = module_.state();
  s.changeArrows = arrows;
  s.changeHeightMap = heightMap;
  s.changeExaggeration = std::clamp(exaggeration, 0.0, 20.0);
  s.changeSkeleton = skeleton;
  emit changeChanged();
}

} // namespace tv
