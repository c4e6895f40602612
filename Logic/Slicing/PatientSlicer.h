#pragma once
/// Reslicing along the patient axes (LPS), whatever the volume's direction matrix (axial,
/// sagittal, coronal or oblique acquisition), in the radiological convention:
///   axial    seen from the feet:  image right = patient left (+L), image down = posterior (+P)
///   coronal  seen from the front: image right = patient left (+L), image down = inferior (-S)
///   sagittal anterior on the left: image right = posterior (+P),   image down = inferior (-S)
/// A plane covers the bounding box of the volume's corner voxel centres projected onto it,
/// with square pixels of `pixelSpacing` mm (default: the smallest voxel spacing, so no
/// acquired detail is lost along any axis). Slices are numbered from the plane's lowest LPS
/// coordinate (patient right, anterior, inferior) in steps of the volume's spacing along the
/// normal (the spacing of the voxel axis closest to the normal).
#include "Core/Image.h"
#include "Core/RigidTransform.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tv {

/// Which patient axis is the plane's normal: sagittal L, coronal P, axial S (the LPS index).
enum class SliceAxis { Sagittal = 0, Coronal = 1, Axial = 2 };

enum class SliceInterpolation { Linear, Nearest };

/// The pixel grid of one resliced plane and its mapping to the world.
struct PatientSliceGrid {
  SliceAxis axis = SliceAxis::Axial;
  int width = 0, height = 0;
  double pixelSpacing = 1;     ///< mm, square pixels
  glm::dvec3 origin{0.0};      ///< LPS mm of the centre of pixel (0, 0), the top-left one
  glm::dvec3 right{1, 0, 0};   ///< LPS unit vector of +u (one pixel to the right)
  glm::dvec3 down{0, 1, 0};    ///< LPS unit vector of +v (one pixel down)
  double position = 0;         ///< the plane's LPS coordinate along its normal (mm)
  double sliceStep = 1;        ///< mm between two slices (scrolling)
  double firstSlice = 0;       ///< the LPS coordinate of slice 0 along the normal
  int sliceCount = 1;

  glm::dvec3 normal() const;
  /// World point (LPS mm) of pixel coordinates (u, v); integers are pixel centres.
  glm::dvec3 pixelToWorld(double u, double v) const { return origin + pixelSpacing * (u * right + v * down); }
  /// Pixel coordinates of the world point's projection onto the plane.
  glm::dvec2 worldToPixel(const glm::dvec3& world) const;
  /// The slice number of the plane (rounded, may lie outside 0..sliceCount-1).
  int sliceIndex() const;
  /// The outer corners of the image (pixel edges) in LPS: top-left, top-right,
  /// bottom-right, bottom-left.
  std::array<glm::dvec3, 4> corners() const;
};

/// The plane through `through` (LPS mm) with the normal `axis` over `volume`'s extent.
/// `pixelSpacing` <= 0: the smallest voxel spacing. `longSide` > 0 instead picks the spacing
/// that makes the longer image side exactly `longSide` pixels.
PatientSliceGrid patientSliceGrid(const Geometry& volume, SliceAxis axis, const glm::dvec3& through, double pixelSpacing = 0,
                                  int longSide = 0);

/// The volume's values on the grid (row-major, top row first); NaN outside the volume (more
/// than half a voxel beyond its corner voxel centres). Rows run in parallel.
/// `gridToVolume` maps the grid's world (e.g. the reference T1's) to the volume's world (a
/// registration's reference-to-series transform); identity by default. Rigid, so each
/// pixel's voxel index stays affine in (u, v) and the fast path holds.
std::vector<float> resliceValues(const ImageF& volume, const PatientSliceGrid& grid,
                                 SliceInterpolation interpolation = SliceInterpolation::Linear,
                                 const RigidTransform& gridToVolume = {});
/// A label volume (masks, tumor index) on the grid, nearest voxel; 0 outside. Its own grid
/// need not be the background's.
std::vector<std::uint8_t> resliceLabels(const ImageU8& labels, const PatientSliceGrid& grid,
                                        const RigidTransform& gridToVolume = {});

/// One value at a world point (hover readout); NaN outside the volume.
float sampleAt(const ImageF& volume, const glm::dvec3& world, SliceInterpolation interpolation = SliceInterpolation::Linear,
               const RigidTransform& worldToVolume = {});
/// The label of the voxel nearest to a world point; 0 outside.
std::uint8_t labelAt(const ImageU8& labels, const glm::dvec3& world);

} // namespace tv
