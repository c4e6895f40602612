#pragma once
/// Surface change of one mask between two time points (thesis 7.3.4), both masks on the
/// same (reference) grid:
///  1. the intersection and its curve skeleton;
///  2. the outer surface voxels: surface voxels of either mask where the other is inactive;
///  3. every surface voxel of each time point is assigned to its closest skeleton point;
///  4. each outer surface voxel gets a change vector from the closest surface voxel of the
///     other time point among those assigned to the same skeleton point (falling back to
///     the other surface's voxel closest to that skeleton point, then to the nearest one);
///     growth when the voxel belongs to the later time point, shrinkage otherwise.
/// An empty intersection has no skeleton: vectors then go to the nearest voxel of the other
/// surface, and `message` says so. Distances are in world mm.
#include "Core/Image.h"

#include <string>
#include <vector>

namespace tv {

struct ChangeVector {
  glm::dvec3 position{0.0};  ///< the outer surface voxel (world mm)
  glm::dvec3 direction{0.0}; ///< unit, from the other surface toward this voxel
  double lengthMm = 0;
  bool growth = false;
};

struct SurfaceChange {
  std::vector<ChangeVector> vectors;
  std::size_t growthVoxels = 0, shrinkVoxels = 0, skeletonPoints = 0;
  double medianMm = 0, maxMm = 0;
  std::vector<glm::dvec3> skeleton; ///< the intersection's skeleton points (world mm)
  std::string message; ///< empty when nothing needs saying
};

/// Throws InputError when the grids differ.
SurfaceChange computeSurfaceChange(const ImageU8& before, const ImageU8& after);

} // namespace tv
