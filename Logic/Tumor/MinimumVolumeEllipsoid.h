#pragma once
/// Minimum-volume enclosing ellipsoid (MVEE) of a component's voxels taken as cubes
/// (thesis 7.6): all eight corners of every voxel, in world mm, so a single voxel gives the
/// sphere around its cube and thin components never make a degenerate point set.
/// Khachiyan's algorithm, with optional Todd-Yildirim away steps, on the convex-hull
/// vertices of the corners (qhull); the ellipsoid is finally scaled so that every corner
/// lies inside.
#include "Core/Geometry.h"

#include <array>
#include <vector>

namespace tv {

struct MveeSettings {
  /// Stop when the duality gap of Khachiyan's algorithm, M_max / (d + 1) - 1, is below it.
  /// The volume is then within (1 + tolerance (d + 1) / d)^(d / 2) of the optimum.
  double tolerance = 1e-4;
  int maxIterations = 200000;
  bool awaySteps = true;     ///< Todd-Yildirim: also shrink weights of interior points
  bool hullReduction = true; ///< run on hull vertices instead of all corners
};

struct Ellipsoid {
  glm::dvec3 center{0.0};
  glm::dvec3 radii{0.0};     ///< semi-axes (mm), largest first
  glm::dmat3 axes{1.0};      ///< columns: unit axis directions, matching radii
  double volumeMm3 = 0;
  int iterations = 0;
  bool converged = false;    ///< the tolerance was reached within maxIterations
  std::size_t points = 0;    ///< points Khachiyan ran on
  /// (x - c)^T shape (x - c) <= 1 inside.
  glm::dmat3 shape{1.0};
};

/// MVEE of a point set (at least 4 affinely independent points).
Ellipsoid minimumVolumeEllipsoid(const std::vector<glm::dvec3>& points, const MveeSettings& settings = {});

/// All distinct corners (world mm) of the given voxels.
std::vector<glm::dvec3> voxelCorners(const std::vector<std::array<int, 3>>& voxels, const Geometry& geometry);

/// Vertices of the convex hull of the points (qhull).
std::vector<glm::dvec3> convexHullVertices(const std::vector<glm::dvec3>& points);

/// The MVEE of a component's voxels as cubes.
Ellipsoid componentEllipsoid(const std::vector<std::array<int, 3>>& voxels, const Geometry& geometry,
                             const MveeSettings& settings = {});

} // namespace tv
