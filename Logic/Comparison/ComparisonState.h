#pragma once
/// The linked state of the TumorComparison views (thesis ch. 7): every view reads it;
/// nothing else links them. Plain data, so scripted tests and the GUI share it. It changes
/// only through TumorComparison's setters (LinkedState.h), which hold every rule about it.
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

/// The context view's clip choices (the panel's list; saved in the settings by number, so
/// the numbers never change): nothing, the context in front of the lens (follows the camera),
/// or the half toward one patient side.
enum class ContextClipMode { None = 0, InFrontOfLens = 1, SuperiorHalf = 2, LeftHalf = 3, AnteriorHalf = 4, RightHalf = 5 };

/// The parts of the state, as bits: a setter returns the parts it changed, and a view
/// renders again only when a part its picture depends on changed
/// (LinkedState::dependencies).
using StateParts = unsigned;
namespace StatePart {
enum : StateParts {
  Study = 1u << 0,           ///< a new study: everything below changed too
  TimePoint = 1u << 1,       ///< whose masks are shown
  Selection = 1u << 2,       ///< the selected regions and their opacities
  Mode = 1u << 3,            ///< overlap regions or whole masks
  Lens = 1u << 4,            ///< centre and radius
  Cursor = 1u << 5,
  Camera = 1u << 6,          ///< the shared orbit
  AxialPlane = 1u << 7,      ///< the closeup's axial plane on or off
  SliceDisplay = 1u << 8,    ///< the 2D views' background, windows, masks, fusion, change outlines
  ChangeSelection = 1u << 9, ///< the change closeup's mask, time points and options
  ContextDisplay = 1u << 10, ///< the context view's TF, brain restriction and clipping
  All = (1u << 11) - 1,
};
}

/// The module's pictures, each with its own dependencies on the state.
enum class ComparisonView { Context, Closeup, Ellipsoids, Change, Slices, Ring, Table };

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
  ContextClipMode clipMode = ContextClipMode::None; ///< what `clip` holds, or the plane in front of the lens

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
