#include "Tumor/SurfaceChange.h"

#include "Core/Error.h"
#include "Tumor/Components.h"
#include "Tumor/CurveSkeleton.h"

#include <algorithm>
#include <limits>

namespace tv {

namespace {

struct Voxel {
  int i, j, k;
  glm::dvec3 world;
};

/// Voxels of `mask` with a face neighbour outside it (or at the grid border).
std::vector<Voxel> surfaceVoxels(const ImageU8& mask, const ImageU8* excluded) {
  std::vector<Voxel> out;
  const auto& s = mask.geometry.size;
  const int nx = int(s[0]), ny = int(s[1]), nz = int(s[2]);
  auto inside = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && mask.at(std::size_t(i), std::size_t(j), std::size_t(k));
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!inside(i, j, k)) continue;
        if (excluded && excluded->at(std::size_t(i), std::size_t(j), std::size_t(k))) continue;
        if (inside(i - 1, j, k) && inside(i + 1, j, k) && inside(i, j - 1, k) && inside(i, j + 1, k) && inside(i, j, k - 1) &&
            inside(i, j, k + 1))
          continue;
        out.push_back({i, j, k, mask.geometry.indexToWorld(glm::dvec3(i, j, k))});
      }
  return out;
}

double distance2(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = a - b;
  return glm::dot(d, d);
}

template <typename Points>
std::size_t closest(const glm::dvec3& p, const Points& points) {
  std::size_t best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < points.size(); ++n)
    if (const double d = distance2(p, points[n].world); d < bestD) bestD = d, best = n;
  return best;
}

} // namespace

SurfaceChange computeSurfaceChange(const ImageU8& fullBefore, const ImageU8& fullAfter) {
  if (!fullBefore.geometry.sameGrid(fullAfter.geometry, 1e-4))
    throw InputError("surface change", "the two masks are not on the same grid (resample them into the reference space first)");
  SurfaceChange result;
  // Work in the box around both masks (one voxel of margin keeps surfaces at the box faces
  // surfaces); world positions come from the cropped geometry and are unchanged.
  const VoxelBox box = boundingBox(fullBefore, 1, &fullAfter);
  if (box.empty()) {
    result.message = "both masks are empty: no change";
    return result;
  }
  const ImageU8 before = crop(fullBefore, box), after = crop(fullAfter, box);
  ImageU8 intersection(before.geometry, 0);
  std::size_t both = 0, countBefore = 0, countAfter = 0;
  for (std::size_t n = 0; n < before.voxels.size(); ++n) {
    const bool a = before.voxels[n] != 0, b = after.voxels[n] != 0;
    intersection.voxels[n] = a && b;
    both += a && b;
    countBefore += a;
    countAfter += b;
  }
  if (countBefore == 0 && countAfter == 0) {
    result.message = "both masks are empty: no change";
    return result;
  }
  if (countBefore == 0 || countAfter == 0) {
    result.message = countBefore == 0 ? "the first mask is empty: everything is growth, without a surface to measure from"
                                      : "the second mask is empty: everything shrank, without a surface to measure to";
    return result;
  }
  std::vector<Voxel> skeleton;
  {
    const ImageU8 s = curveSkeleton(intersection);
    const auto& size = s.geometry.size;
    for (std::size_t k = 0; k < size[2]; ++k)
      for (std::size_t j = 0; j < size[1]; ++j)
        for (std::size_t i = 0; i < size[0]; ++i)
          if (s.at(i, j, k)) skeleton.push_back({int(i), int(j), int(k), s.geometry.indexToWorld(glm::dvec3(i, j, k))});
  }
  result.skeletonPoints = skeleton.size();
  for (const Voxel& v : skeleton) result.skeleton.push_back(v.world);
  if (both == 0) result.message = "the masks do not intersect: change is measured to the nearest voxel of the other surface";

  // Full surfaces of both time points, bucketed by their closest skeleton point.
  const std::vector<Voxel> surface[2] = {surfaceVoxels(before, nullptr), surfaceVoxels(after, nullptr)};
  std::vector<std::vector<std::size_t>> assigned[2];
  std::vector<std::size_t> closestSurfaceOfSkeleton[2];
  for (int t = 0; t < 2; ++t) {
    assigned[t].assign(skeleton.size(), {});
    if (!skeleton.empty())
      for (std::size_t n = 0; n < surface[t].size(); ++n) assigned[t][closest(surface[t][n].world, skeleton)].push_back(n);
    for (const Voxel& s : skeleton) closestSurfaceOfSkeleton[t].push_back(closest(s.world, surface[t]));
  }
  // Outer surface voxels: of each mask where the other is inactive.
  const std::vector<Voxel> outer[2] = {surfaceVoxels(before, &after), surfaceVoxels(after, &before)};
  for (int t = 0; t < 2; ++t) {
    const int other = 1 - t;
    for (const Voxel& v : outer[t]) {
      std::size_t match;
      if (skeleton.empty()) {
        match = closest(v.world, surface[other]);
      } else {
        const std::size_t s = closest(v.world, skeleton);
        const auto& bucket = assigned[other][s];
        if (bucket.empty()) {
          match = closestSurfaceOfSkeleton[other][s];
        } else {
          double bestD = std::numeric_limits<double>::infinity();
          match = bucket.front();
          for (std::size_t n : bucket)
            if (const double d = distance2(v.world, surface[other][n].world); d < bestD) bestD = d, match = n;
        }
      }
      ChangeVector c;
      c.position = v.world;
      const glm::dvec3 delta = v.world - surface[other][match].world;
      c.lengthMm = glm::length(delta);
      c.direction = c.lengthMm > 0 ? delta / c.lengthMm : glm::dvec3(0.0);
      c.growth = t == 1; // the voxel belongs to the later time point
      (c.growth ? result.growthVoxels : result.shrinkVoxels)++;
      result.vectors.push_back(c);
    }
  }
  if (!result.vectors.empty()) {
    std::vector<double> lengths;
    for (const auto& v : result.vectors) lengths.push_back(v.lengthMm);
    std::sort(lengths.begin(), lengths.end());
    const std::size_t m = lengths.size() / 2;
    result.medianMm = lengths.size() % 2 ? lengths[m] : 0.5 * (lengths[m - 1] + lengths[m]);
    result.maxMm = lengths.back();
  }
  return result;
}

} // namespace tv
