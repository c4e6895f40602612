#pragma once
/// The linked state of the TumorComparison views as a QObject: every view edits the state
/// through these setters and redraws on the signals; the state itself (and every rule
/// about it) is Logic's TumorComparison.
#include "Comparison/TumorComparison.h"

#include <QObject>

namespace tv {

class ComparisonStateModel : public QObject {
  Q_OBJECT
public:
  explicit ComparisonStateModel(TumorComparison& module, QObject* parent = nullptr) : QObject(parent), module_(module) {}
  TumorComparison& module() { return module_; }
  const ComparisonState& state() const { return module_.state(); }

  void toggleRegion(int code);
  /// The overlap table's edits (TumorComparison::setRowVisible / setOpacity); both emit
  /// selectionChanged, so the closeup, the ring and the ellipsoid diagram follow.
  void setRowVisible(int code, bool visible);
  void setOpacity(int code, double opacity);
  void setLens(const glm::dvec3& centre, double radiusMm);
  void setCursor(const glm::dvec3& world);
  void setOrbit(double azimuthDeg, double elevationDeg);
  void setOverlapMode(bool overlaps);
  void setTimePoint(int timePoint);
  void setShowAxialPlane(bool show);
  /// The grey window of the 2D views (value lo..hi -> black..white); hi > lo.
  void setWindow(double lo, double hi);
  /// The change closeup's mask (1 T1, 2 T2, 4 PET) and time points (0/1, different), and its options.
  void setChange(int mask, int from, int to);
  void setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton);
  /// After TumorComparison::load / loadStudy.
  void studyLoaded() { emit studyChanged(); }

signals:
  void studyChanged();
  void selectionChanged();
  void lensChanged();
  void cursorChanged();
  void cameraChanged();
  void modeChanged();
  void planeChanged();
  void windowChanged();
  void changeChanged(); ///< the change closeup's selection or options (the 2D views follow the selection)

private:
  TumorComparison& module_;
};

} // namespace tv
