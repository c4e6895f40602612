#pragma once
/// The linked state of the TumorComparison views (thesis ch. 7): every view reads it and
/// edits it; nothing else links them. Plain data, so scripted tests and the GUI share it.
#include "Rendering/TransferFunction.h"

#include <glm/glm.hpp>

#include <array>

namespace tv {

/// What the 2D views show under the masks: a series of the shown time point, or the PET
/// fused over the T1 (hot colour map, its own window and opacity).
enum class SliceBackground { T1 = 0, T2 = 1, Pet = 2, PetOverT1 = 3 };

/// What of the context the TCV draws (the tumor is never clipped): the part inside a box of
/// the volume's extent (fractions 0..1 of each voxel axis) and on the kept side of a plane.
struct ContextClip {
  glm::dvec3 boxLo{0.0}, boxHi{1.0}; ///< fractions of the index extent, per voxel axis
  bool plane = false;
  glm::dvec3 planePoint{0.0};        ///< LPS mm
  glm::dvec3 planeNormal{0, -1, 0};  ///< LPS; the context on this side of the plane is removed
  bool active() const { return plane || boxLo != glm::dvec3(0.0) || boxHi != glm::dvec3(1.0); }
};

struct ComparisonState {
  int timePoint = 0;                 ///< 0 or 1: which time point's masks are shown
  glm::dvec3 lensCentre{0.0};        ///< LPS mm
  double lensRadiusMm = 20;
  std::array<bool, 8> selected{};    ///< by overlap code 1..7: opaque in the TIC
  /// The overlap table's opacity sliders, 0..1: by overlap code 1..7 in overlap mode; in mask
  /// mode codes 1, 2, 4 are the masks T1, T2, PET. Scales the closeup's opacity inside the
  /// lens and (codes 1, 2, 4) the ellipsoids' of that mask.
  std::array<double, 8> opacity{1, 1, 1, 1, 1, 1, 1, 1};
  bool overlapMode = true;           ///< ring diagram: overlap regions (true) or whole masks
  glm::dvec3 cursor{0.0};            ///< LPS mm: the 3D point under the cursor (2D slices follow)
  bool cursorValid = false;
  double azimuthDeg = 30, elevationDeg = 15; ///< camera orbit shared by TCV, TIC and ellipsoids
  double zoom = 1.0;
  bool showAxialPlane = false;       ///< the current axial slice as a plane in the TIC (the patient axial plane)
  /// The change closeup's selection (thesis 7.3.4): one mask (1 T1, 2 T2, 4 PET) from time
  /// point changeFrom to changeTo; the 2D views draw that mask's two contours (solid
  /// changeFrom, dashed changeTo). Its display options follow.
  int changeMask = 1;
  int changeFrom = 0, changeTo = 1;
  bool changeArrows = false, changeHeightMap = false, changeSkeleton = false;
  double changeExaggeration = 2;

  /// Mask bits (1 T1, 2 T2, 4 PET) shown in mask mode: a mask is shown while its single
  /// region is selected (the ring and the table switch all of a mask's regions together).
  int shownMasks() const { return (selected[1] ? 1 : 0) | (selected[2] ? 2 : 0) | (selected[4] ? 4 : 0); }
  // 2D views
  SliceBackground background = SliceBackground::T1;
  bool nearestBackground = false;    ///< nearest-neighbour background (linear by default); masks are always nearest
  double maskOpacity = 0.45;         ///< filled masks over the background
  bool maskContours = false;         ///< masks as outlines instead of filled
  double fusionOpacity = 0.5;        ///< PET over T1
  /// Whether the 2D views draw the outlines of the change closeup's mask (changeMask) at
  /// both time points (time point 1 solid, time point 2 dashed).
  bool changeOutlines = false;
  // Tumor context view
  TransferFunction contextTf;        ///< set from the t1-brain preset at load; edited in the TF editor
  bool contextInBrain = false;       ///< context restricted to the study's brain mask (when it has one)
  ContextClip clip;
  bool clipInFrontOfLens = false;    ///< cut away the context between the camera and the lens centre (follows the camera)

  static ComparisonState allSelected() {
    ComparisonState s;
    for (int c = 1; c < 8; ++c) s.selected[std::size_t(c)] = true;
    return s;
  }
};

/// Overlap colours (DESIGN.md): T1 red, T2 green, PET blue, overlaps their sums.
inline glm::vec3 overlapColour(int code) {
  return glm::vec3(code & 1 ? 1.f : 0.f, code & 2 ? 1.f : 0.f, code & 4 ? 1.f : 0.f);
}

} // namespace tv
