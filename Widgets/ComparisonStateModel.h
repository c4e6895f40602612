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
  /// A window preset (brain, t2, pet-suv) for the shown background; false (and the reason in
  /// `why`) when it does not apply.
  bool applyWindowPreset(const std::string& name, std::string* why = nullptr);
  void setFusionWindow(double lo, double hi);
  void setBackground(SliceBackground background);
  void setMaskOpacity(double opacity);
  void setMaskContours(bool contours);
  void setFusionOpacity(double opacity);
  void setNearestBackground(bool nearest);
  /// Whether the 2D views draw the change closeup's mask at both time points (1 solid, 2 dashed).
  void setChangeOutlines(bool on);
  /// The tumor context view's TF, its restriction to the brain mask, and its clipping.
  void setContextTf(const TransferFunction& tf);
  void setContextInBrain(bool inBrain);
  /// Clip mode: 0 none, 1 in front of the lens, 2 superior half, 3 patient-left half,
  /// 4 anterior half, 5 patient-right half (cut away).
  void setContextClip(int mode);
  int contextClip() const { return clipMode_; }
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
  void contextChanged();

private:
  TumorComparison& module_;
  int clipMode_ = 0;
};

} // namespace tv
