#pragma once
/// The linked state of the TumorComparison views as a QObject: every view edits the state
/// through these setters and hears of every edit through changed(); the state itself and
/// every rule about it (ranges, clamps, which parts an edit changes, which views depend on
/// them) is Logic's TumorComparison (LinkedState.h). The GUI's edits clamp into the ranges
/// (OutOfRange::Clamp): a drag stops at the end of its range.
#include "Comparison/TumorComparison.h"

#include <QObject>

namespace tv {

class ComparisonStateModel : public QObject {
  Q_OBJECT
public:
  explicit ComparisonStateModel(TumorComparison& module, QObject* parent = nullptr) : QObject(parent), module_(module) {}
  /// The module, read-only: edits go through the setters below, so every view hears of them.
  const TumorComparison& module() const { return module_; }
  const ComparisonState& state() const { return module_.state(); }
  /// The context view's caches (one context-view render at a time uses them).
  EffectGraph& contextGraph() { return module_.graph(); }
  /// Whether an edit of `parts` changed what `view` shows (TumorComparison::dependencies).
  bool affects(unsigned parts, ComparisonView view) const { return (parts & module_.dependencies(view)) != 0; }

  /// The ring's segment click (TumorComparison::toggleSegment) and the overlap table's edits.
  void toggleSegment(int code);
  void setRowVisible(int code, bool visible);
  void setOpacity(int code, double opacity);
  void setLens(const glm::dvec3& centre, double radiusMm);
  void setCursor(const glm::dvec3& world);
  void setOrbit(double azimuthDeg, double elevationDeg);
  void setOverlapMode(bool overlaps);
  void setTimePoint(int timePoint);
  void setShowAxialPlane(bool show);
  /// The grey window of the 2D views (value lo..hi -> black..white).
  void setWindow(double lo, double hi);
  void setFusionWindow(double lo, double hi);
  /// A window preset (brain, t2, pet-suv) for the shown background; false (and the reason in
  /// `why`) when it does not apply.
  bool applyWindowPreset(const std::string& name, std::string* why = nullptr);
  /// The change closeup's mask (1 T1, 2 T2, 4 PET) and time points (0/1, different), and its options.
  void setChange(int mask, int from, int to);
  void setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton);
  void setBackground(SliceBackground background);
  void setMaskOpacity(double opacity);
  void setMaskContours(bool contours);
  void setFusionOpacity(double opacity);
  void setNearestBackground(bool nearest);
  void setChangeOutlines(bool on);
  /// The tumor context view's TF, its restriction to the brain mask, and its clipping
  /// (ContextClipMode by number, as the panel's list and the settings hold it; InputError
  /// for a number that is none).
  void setContextTf(const TransferFunction& tf);
  void setContextInBrain(bool inBrain);
  void setContextClip(int mode);
  int contextClip() const { return int(module_.state().clipMode); }
  /// After TumorComparison::load / loadStudy: every part changed.
  void studyLoaded() { emit changed(StatePart::All); }

signals:
  /// After every edit that changed something: the parts it changed (StatePart bits).
  void changed(unsigned parts);

private:
  void publish(StateParts parts) {
    if (parts) emit changed(parts);
  }
  TumorComparison& module_;
};

} // namespace tv
