#include "ComparisonStateModel.h"

#include "Core/Error.h"

namespace tv {

namespace {
constexpr OutOfRange kClamp = OutOfRange::Clamp;
} // namespace

void ComparisonStateModel::toggleSegment(int code) { publish(module_.toggleSegment(code)); }

void ComparisonStateModel::setRowVisible(int code, bool visible) { publish(module_.setRowVisible(code, visible)); }

void ComparisonStateModel::setOpacity(int code, double opacity) { publish(module_.setOpacity(code, opacity, kClamp)); }

void ComparisonStateModel::setLens(const glm::dvec3& centre, double radiusMm) { publish(module_.setLens(centre, radiusMm, kClamp)); }

void ComparisonStateModel::setCursor(const glm::dvec3& world) { publish(module_.setCursor(world)); }

void ComparisonStateModel::setOrbit(double azimuthDeg, double elevationDeg) { publish(module_.setOrbit(azimuthDeg, elevationDeg, kClamp)); }

void ComparisonStateModel::setOverlapMode(bool overlaps) { publish(module_.setOverlapMode(overlaps)); }

void ComparisonStateModel::setTimePoint(int timePoint) { publish(module_.setTimePoint(timePoint)); }

void ComparisonStateModel::setShowAxialPlane(bool show) { publish(module_.setShowAxialPlane(show)); }

void ComparisonStateModel::setWindow(double lo, double hi) { publish(module_.setWindow(lo, hi, kClamp)); }

void ComparisonStateModel::setFusionWindow(double lo, double hi) { publish(module_.setWindow(SeriesPet, ValueWindow{lo, hi}, kClamp)); }

bool ComparisonStateModel::applyWindowPreset(const std::string& name, std::string* why) {
  try {
    publish(module_.applyWindowPreset(name));
  } catch (const InputError& e) {
    if (why) *why = e.what();
    return false;
  }
  return true;
}

void ComparisonStateModel::setChange(int mask, int from, int to) { publish(module_.setChange(mask, from, to)); }

void ComparisonStateModel::setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton) {
  publish(module_.setChangeOptions(arrows, heightMap, exaggeration, skeleton, kClamp));
}

void ComparisonStateModel::setBackground(SliceBackground background) { publish(module_.setBackground(background)); }

void ComparisonStateModel::setMaskOpacity(double opacity) { publish(module_.setMaskOpacity(opacity, kClamp)); }

void ComparisonStateModel::setMaskContours(bool contours) { publish(module_.setMaskContours(contours)); }

void ComparisonStateModel::setFusionOpacity(double opacity) { publish(module_.setFusionOpacity(opacity, kClamp)); }

void ComparisonStateModel::setNearestBackground(bool nearest) { publish(module_.setNearestBackground(nearest)); }

void ComparisonStateModel::setChangeOutlines(bool on) { publish(module_.setChangeOutlines(on)); }

void ComparisonStateModel::setContextTf(const TransferFunction& tf) { publish(module_.setContextTf(tf)); }

void ComparisonStateModel::setContextInBrain(bool inBrain) { publish(module_.setContextInBrain(inBrain)); }

void ComparisonStateModel::setContextClip(int mode) { publish(module_.setContextClip(ContextClipMode(mode))); }

} // namespace tv
