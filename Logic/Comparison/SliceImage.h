#pragma once
/// The 2D views of TumorComparison: an axial, coronal or sagittal slice of the context
/// volume (grey, windowed) with the masks of one time point overlaid in the overlap colours
/// and the lens drawn as its circle of intersection with the slice plane (red).
/// Pixel (u, v): axial = (i, j), coronal = (i, k), sagittal = (j, k), with k (superior)
/// drawn upward; one pixel per voxel.
#include "Comparison/ComparisonState.h"
#include "Core/Image.h"
#include "IO/PngIO.h"

namespace tv {

enum class SliceAxis { Sagittal = 0, Coronal = 1, Axial = 2 };

struct SliceRequest {
  const ImageF* context = nullptr;
  const ImageU8* index = nullptr; ///< on the context's grid; may be null
  int timePoint = 0;
  SliceAxis axis = SliceAxis::Axial;
  int slice = 0;                  ///< voxel index along the axis
  double windowLo = 0, windowHi = 1;
  double maskOpacity = 0.45;
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 0;        ///< 0: no lens circle
};

RgbImage renderSlice(const SliceRequest& request);
/// Voxel index (i, j, k) of the image pixel (u, v) on the request's slice.
glm::ivec3 sliceVoxel(const SliceRequest& request, int u, int v);
/// The slice indices (sagittal i, coronal j, axial k) through a world point, clamped.
glm::ivec3 slicesThrough(const Geometry& geometry, const glm::dvec3& world);

} // namespace tv
