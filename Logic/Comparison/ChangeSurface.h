#pragma once
/// The surface of the change closeup (thesis 7.3.4): one mask (T1, T2 or PET) at two time
/// points of the tumor index (already in the reference space), the outer surface of their
/// union as a triangle mesh in world mm, and on every vertex the signed distance of
/// computeSurfaceChange's matched vector there: > 0 where the surface grew from `from` to
/// `to`, < 0 where it shrank, 0 where both time points share the surface, NaN where nothing
/// can be measured (one time point empty). Built once per mask and pair (ChangeSurfaceCache).
#include "Core/Image.h"
#include "Tumor/SurfaceChange.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tv {

struct ChangeSurface {
  int mask = 1;         ///< 1 T1, 2 T2, 4 PET
  int from = 0, to = 1; ///< time points (0 or 1): the change is from `from` to `to`
  Geometry grid;        ///< the tumor index's grid (voxel positions in the hover readout)
  SurfaceChange change; ///< before = `from`, after = `to`
  std::vector<glm::dvec3> positions; ///< world mm
  std::vector<glm::dvec3> normals;   ///< unit, outward
  std::vector<float> signedMm;       ///< per vertex, see above
  /// signedMm smoothed over the mesh (a few rounds of averaging with the edge neighbours):
  /// the height map's displacement, which voxel-sized steps of signedMm would tear apart.
  std::vector<float> smoothedMm;
  std::vector<glm::vec3> motion;     ///< per vertex: unit direction the surface moved from `from` to `to` (0: none)
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// The intersection's skeleton as segments between 26-adjacent skeleton voxels (world mm).
  std::vector<std::pair<glm::dvec3, glm::dvec3>> skeletonSegments;
  std::string message; ///< empty when nothing needs saying
  bool empty() const { return triangles.empty(); }
};

/// One mask of one time point of a tumor index as 0/1 voxels; `mask` 1, 2 or 4.
ImageU8 maskAt(const ImageU8& index, int mask, int timePoint);
/// Throws InputError for a mask other than 1, 2, 4 or time points other than 0/1 or equal.
ChangeSurface buildChangeSurface(const ImageU8& index, int mask, int from, int to);
/// The mask (1, 2 or 4) whose voxels differ most between the two time points (the size of
/// the symmetric difference); T1 when nothing changes.
int largestChangeMask(const ImageU8& index);
/// Area-weighted vertex normals of a closed mesh, oriented outward (positive volume).
std::vector<glm::dvec3> vertexNormals(const std::vector<glm::dvec3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Arrow thinning for a readable density: indices of `vectors`, longest first, such that no
/// two kept vectors' surface points lie closer than `spacingMm`; a vector is dropped only
/// for a kept one at least as long within `spacingMm`. At most `maxCount`.
std::vector<std::size_t> thinArrows(const std::vector<ChangeVector>& vectors, double spacingMm, std::size_t maxCount);

/// "T1", "T2", "PET" for 1, 2, 4.
const char* changeMaskName(int mask);

} // namespace tv
