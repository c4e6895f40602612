#pragma once
/// The 2D views: a background volume resliced along the patient axes (PatientSlicer; grey,
/// windowed, linear or nearest), optionally a PET fused over it (hot colour map, its own
/// window and opacity: pixel = (1 - opacity) * grey + opacity * hot(PET) where the PET lies
/// above the window's low end, the grey alone below it), the masks of one
/// time point of a tumor index overlaid in the overlap colours (nearest; the index may lie on
/// any grid; filled with an opacity, or as outlines), the two time points' outlines of one
/// mask (time point 1 solid, time point 2 dashed: the surface-change view's mask), the lens
/// drawn as its circle of intersection with the plane (red), and optionally the annotations
/// burnt in. Used by TumorComparison (workstation, `tumorvis compare`) and `tumorvis slice`.
#include "Comparison/ComparisonState.h"
#include "Core/Image.h"
#include "IO/PngIO.h"
#include "Slicing/PatientSlicer.h"
#include "Slicing/SliceAnnotation.h"

namespace tv {

struct SliceRequest {
  const ImageF* background = nullptr;
  RigidTransform backgroundTransform;  ///< plane world (the index's, the reference) -> background's world
  const Geometry* frame = nullptr;     ///< the plane covers this grid's extent; null: the background's
  const ImageF* fusion = nullptr;      ///< PET drawn over the background; may be null
  RigidTransform fusionTransform;      ///< plane world -> fusion's world
  double fusionLo = 0, fusionHi = 6;   ///< fusion window (SUV 0..6 by default)
  double fusionOpacity = 0.5;
  const ImageU8* index = nullptr;  ///< tumor index (bits as in DESIGN.md); may be null
  int timePoint = 0;
  SliceAxis axis = SliceAxis::Axial;
  glm::dvec3 through{0.0};         ///< LPS mm: a point of the plane
  double pixelSpacing = 0;         ///< mm; 0: the background's smallest spacing
  int longSide = 0;                ///< > 0: pixels of the longer side instead of pixelSpacing
  SliceInterpolation interpolation = SliceInterpolation::Linear;
  double windowLo = 0, windowHi = 1;
  double maskOpacity = 0.45;
  bool maskContours = false;       ///< masks as outlines (full colour) instead of filled
  int changeMask = 0;              ///< 1 T1, 2 T2, 4 PET: outlines of that mask, time point 1 solid, 2 dashed; 0 off
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 0;         ///< 0: no lens circle
  bool annotate = false;           ///< burn letters, position and scale bar into the image
};

struct SliceResult {
  RgbImage image;
  PatientSliceGrid grid;
  SliceAnnotation annotation;
  /// Finite background values on the plane (both NaN when the plane misses the volume).
  float valueMin = 0, valueMax = 0;
};

SliceResult renderSlice(const SliceRequest& request);
/// The voxel indices (i, j, k) nearest to a world point, clamped to the grid.
glm::ivec3 slicesThrough(const Geometry& geometry, const glm::dvec3& world);

} // namespace tv
