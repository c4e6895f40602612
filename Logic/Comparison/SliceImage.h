#pragma once
/// The 2D views: a background volume resliced along the patient axes (PatientSlicer; grey,
/// windowed, linear or nearest), the masks of one time point of a tumor index overlaid in the
/// overlap colours (nearest; the index may lie on any grid), the lens drawn as its circle of
/// intersection with the plane (red), and optionally the annotations burnt in. Used by
/// TumorComparison (workstation, `tumorvis compare`) and `tumorvis slice`.
#include "Comparison/ComparisonState.h"
#include "Core/Image.h"
#include "IO/PngIO.h"
#include "Slicing/PatientSlicer.h"
#include "Slicing/SliceAnnotation.h"

namespace tv {

struct SliceRequest {
  const ImageF* background = nullptr;
  const ImageU8* index = nullptr;  ///< tumor index (bits as in DESIGN.md); may be null
  int timePoint = 0;
  SliceAxis axis = SliceAxis::Axial;
  glm::dvec3 through{0.0};         ///< LPS mm: a point of the plane
  double pixelSpacing = 0;         ///< mm; 0: the background's smallest spacing
  int longSide = 0;                ///< > 0: pixels of the longer side instead of pixelSpacing
  SliceInterpolation interpolation = SliceInterpolation::Linear;
  double windowLo = 0, windowHi = 1;
  double maskOpacity = 0.45;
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
