#pragma once
/// The linked state of the TumorComparison views behind its rules. The state is read-only
/// outside (state()); these setters are the only way in, and every range, every clamp and
/// what each edit changes (so which views render again: dependencies()) is decided here,
/// once, for the GUI, the CLI and Python alike. TumorComparison adds the rules that need the
/// loaded study (brain mask, clipping, windows).
#include "Comparison/ComparisonState.h"

#include <array>
#include <string>

namespace tv {

/// What a setter does with a number outside its range: refuse it (InputError: the CLI,
/// Python, scripts) or clamp it into the range (the GUI's drags and sliders).
enum class OutOfRange { Refuse, Clamp };

class LinkedState {
public:
  /// The lens radius, mm, for every caller: a GUI drag stops at the ends, the CLI's --lens
  /// and Python's set_lens refuse what lies outside.
  static constexpr double kLensRadiusMinMm = 1.0, kLensRadiusMaxMm = 1000.0;
  /// The orbit's elevation, degrees either side of the horizon (the camera's up vector
  /// degenerates at the poles).
  static constexpr double kElevationLimitDeg = 89.0;
  /// The change closeup's height-map exaggeration.
  static constexpr double kExaggerationMin = 0.1, kExaggerationMax = 20.0;
  /// Throws InputError ("SUBJECT: must be within 1..1000 mm, not R") unless the radius is
  /// in the range: what setLens refuses, for callers that check their input before loading
  /// a study (the CLI names its option as the subject).
  static void checkLensRadius(double radiusMm, const std::string& subject = "lens radius");

  const ComparisonState& state() const { return state_; }

  /// Each setter returns the parts of the state it changed (0 when nothing changed) and
  /// throws InputError for what it refuses, changing nothing then.
  /// Lens centre (finite, LPS mm) and radius (kLensRadiusMinMm..kLensRadiusMaxMm).
  StateParts setLens(const glm::dvec3& centre, double radiusMm, OutOfRange outside = OutOfRange::Refuse);
  /// The 3D point under the cursor (finite, LPS mm); the 2D views follow it.
  StateParts setCursor(const glm::dvec3& world);
  /// No cursor: the 2D views pass through the lens centre.
  StateParts clearCursor();
  /// The shared orbit: any finite azimuth, elevation within +-kElevationLimitDeg.
  StateParts setOrbit(double azimuthDeg, double elevationDeg, OutOfRange outside = OutOfRange::Refuse);
  /// 0 or 1: whose masks every view shows.
  StateParts setTimePoint(int timePoint);
  /// Overlap regions (true) or whole masks in the ring, the table and the closeup.
  StateParts setOverlapMode(bool overlaps);
  /// Exactly these overlap regions (by code 1..7; index 0 is ignored) selected.
  StateParts setSelected(const std::array<bool, 8>& selected);
  /// Flips one overlap region's selection (code 1..7), whatever the mode.
  StateParts toggleRegion(int code);
  /// A click on the ring's segment `code`: overlap mode flips that region; mask mode (codes
  /// 1, 2, 4) switches every region of that mask to the opposite of the mask's own region.
  StateParts toggleSegment(int code);
  /// The overlap table's check box: overlap mode the region, mask mode every region of the
  /// mask (OverlapTable.h's setRowVisible).
  StateParts setRowVisible(int code, bool visible);
  /// The overlap table's slider of a code (1..7), 0..1.
  StateParts setOpacity(int code, double opacity, OutOfRange outside = OutOfRange::Refuse);
  StateParts setShowAxialPlane(bool show);
  StateParts setBackground(SliceBackground background);
  /// Filled masks and the fused PET over the background, 0..1.
  StateParts setMaskOpacity(double opacity, OutOfRange outside = OutOfRange::Refuse);
  StateParts setFusionOpacity(double opacity, OutOfRange outside = OutOfRange::Refuse);
  StateParts setMaskContours(bool contours);
  StateParts setNearestBackground(bool nearest);
  /// Whether the 2D views draw the change closeup's mask at both time points.
  StateParts setChangeOutlines(bool on);
  /// The change closeup's mask (1 T1, 2 T2, 4 PET) from time point `from` to `to` (0 or 1,
  /// different).
  StateParts setChange(int mask, int from, int to);
  /// Its display options; the exaggeration (kExaggerationMin..kExaggerationMax) is the
  /// height map's.
  StateParts setChangeOptions(bool arrows, bool heightMap, double exaggeration, bool skeleton,
                              OutOfRange outside = OutOfRange::Refuse);
  /// The context view's transfer function.
  StateParts setContextTf(const TransferFunction& tf);

  /// The parts of the state a view's picture depends on now: a view renders again after an
  /// edit only when it changed one of them (the context view's request holds the lens only
  /// while the context is clipped in front of it; the closeup's the cursor and the window
  /// only while it shows the axial plane; the 2D views' the change selection only while
  /// they draw its outlines).
  StateParts dependencies(ComparisonView view) const;

protected:
  ComparisonState state_ = ComparisonState::allSelected();
};

} // namespace tv
