#include "Comparison/ChangeSurface.h"

#include "Core/Error.h"
#include "Tumor/Components.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace tv {

const char* changeMaskName(int mask) { return mask == 1 ? "T1" : mask == 2 ? "T2" : "PET"; }

ImageU8 maskAt(const ImageU8& index, int mask, int timePoint) {
  ImageU8 out(index.geometry, 0);
  const int bit = mask << (3 * timePoint);
  for (std::size_t n = 0; n < index.voxels.size(); ++n) out.voxels[n] = (index.voxels[n] & bit) ? 1 : 0;
  return out;
}

int largestChangeMask(const ImageU8& index) {
  int best = 1;
  std::size_t bestCount = 0;
  for (int mask : {1, 2, 4}) {
    std::size_t differing = 0;
    for (std::uint8_t v : index.voxels) differing += bool(v & mask) != bool(v & (mask << 3));
    if (differing > bestCount) bestCount = differing, best = mask;
  }
  return best;
}

std::vector<glm::dvec3> vertexNormals(const std::vector<glm::dvec3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<glm::dvec3> normals(positions.size(), glm::dvec3(0.0));
  double volume = 0;
  for (const auto& t : triangles) {
    const glm::dvec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a); // length = twice the area: area weighting
    for (std::uint32_t v : t) normals[v] += n;
    volume += glm::dot(a, glm::cross(b, c));
  }
  const double sign = volume < 0 ? -1.0 : 1.0; // the winding depends on the grid's handedness
  for (glm::dvec3& n : normals) {
    const double length = glm::length(n);
    n = length > 0 ? sign * n / length : glm::dvec3(0.0);
  }
  return normals;
}

std::vector<std::size_t> thinArrows(const std::vector<ChangeVector>& vectors, double spacingMm, std::size_t maxCount) {
  std::vector<std::size_t> order(vectors.size());
  for (std::size_t n = 0; n < order.size(); ++n) order[n] = n;
  // Longest first; ties by index keep the result deterministic.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return vectors[a].lengthMm > vectors[b].lengthMm; });
  const double cell = std::max(spacingMm, 1e-6);
  auto key = [cell](const glm::dvec3& p) {
    const auto c = glm::floor(p / cell);
    return (std::int64_t(c.x) * 73856093) ^ (std::int64_t(c.y) * 19349663) ^ (std::int64_t(c.z) * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid; // kept arrows by cell
  std::vector<std::size_t> kept;
  for (std::size_t n : order) {
    if (kept.size() >= maxCount) break;
    const glm::dvec3 p = vectors[n].position;
    bool crowded = false;
    for (int dz = -1; dz <= 1 && !crowded; ++dz)
      for (int dy = -1; dy <= 1 && !crowded; ++dy)
        for (int dx = -1; dx <= 1 && !crowded; ++dx) {
          const auto it = grid.find(key(p + glm::dvec3(dx, dy, dz) * cell));
          if (it == grid.end()) continue;
          for (std::size_t k : it->second)
            if (glm::length(vectors[k].position - p) < spacingMm) {
              crowded = true;
              break;
            }
        }
    if (crowded) continue;
    grid[key(p)].push_back(n);
    kept.push_back(n);
  }
  return kept;
}

namespace {

/// The union's outer surface in the crop's index space: the binary union smoothed by VTK's
/// Gaussian (sigma one voxel, so the surface is not staircased) and its 0.5 isosurface by
/// flying edges.
void extractSurface(const ImageU8& before, const ImageU8& after, std::vector<glm::dvec3>& indexPositions,
                    std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const auto& n = before.geometry.size;
  vtkNew<vtkImageData> image;
  image->SetDimensions(int(n[0]), int(n[1]), int(n[2]));
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(vtkIdType(before.voxels.size()));
  for (std::size_t v = 0; v < before.voxels.size(); ++v) values->SetValue(vtkIdType(v), (before.voxels[v] || after.voxels[v]) ? 1.f : 0.f);
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(image);
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(1.0, 1.0, 1.0);
  smooth->SetRadiusFactors(2.0, 2.0, 2.0);
  vtkNew<vtkFlyingEdges3D> surface;
  surface->SetInputConnection(smooth->GetOutputPort());
  surface->SetValue(0, 0.5);
  surface->ComputeNormalsOff();
  surface->ComputeGradientsOff();
  surface->ComputeScalarsOff();
  surface->Update();
  vtkPolyData* mesh = surface->GetOutput();
  indexPositions.resize(std::size_t(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p) {
    double x[3];
    mesh->GetPoint(p, x);
    indexPositions[std::size_t(p)] = glm::dvec3(x[0], x[1], x[2]);
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
    if (ids->GetNumberOfIds() == 3)
      triangles.push_back({std::uint32_t(ids->GetId(0)), std::uint32_t(ids->GetId(1)), std::uint32_t(ids->GetId(2))});
}

/// Jacobi rounds of averaging each vertex with its edge neighbours (NaN stays NaN).
std::vector<float> smoothOverMesh(const std::vector<float>& values, const std::vector<std::array<std::uint32_t, 3>>& triangles, int rounds) {
  std::vector<std::vector<std::uint32_t>> neighbours(values.size());
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      neighbours[t[std::size_t(e)]].push_back(t[std::size_t((e + 1) % 3)]);
      neighbours[t[std::size_t((e + 1) % 3)]].push_back(t[std::size_t(e)]);
    }
  std::vector<float> current = values, next(values.size());
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t v = 0; v < current.size(); ++v) {
      double sum = current[v];
      int count = 1;
      if (std::isnan(current[v])) {
        next[v] = current[v];
        continue;
      }
      for (std::uint32_t n : neighbours[v])
        if (!std::isnan(current[n])) sum += current[n], ++count;
      next[v] = float(sum / count);
    }
    std::swap(current, next);
  }
  return current;
}

} // namespace

ChangeSurface buildChangeSurface(const ImageU8& index, int mask, int from, int to) {
  if (mask != 1 && mask != 2 && mask != 4) throw InputError("surface change", "the mask must be T1, T2 or PET");
  if (from < 0 || from > 1 || to < 0 || to > 1 || from == to) throw InputError("surface change", "the time points must be 1 and 2");
  ChangeSurface out;
  out.mask = mask;
  out.from = from;
  out.to = to;
  out.grid = index.geometry;
  const ImageU8 fullBefore = maskAt(index, mask, from), fullAfter = maskAt(index, mask, to);
  out.change = computeSurfaceChange(fullBefore, fullAfter);
  out.message = out.change.message;
  // Two voxels of margin: the smoothed union stays closed inside the crop.
  const VoxelBox box = boundingBox(fullBefore, 2, &fullAfter);
  if (box.empty()) return out;
  const ImageU8 before = crop(fullBefore, box), after = crop(fullAfter, box);
  const Geometry& g = before.geometry;
  const int nx = int(g.size[0]), ny = int(g.size[1]), nz = int(g.size[2]);
  auto at = [&](int i, int j, int k) { return std::size_t(i) + g.size[0] * (std::size_t(j) + g.size[1] * std::size_t(k)); };
  auto inUnion = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return false;
    const std::size_t v = at(i, j, k);
    return before.voxels[v] || after.voxels[v];
  };

  // The signed change on the union's surface voxels: ±length of the matched vector where
  // only one time point has the voxel, 0 where both have it (NaN: not measured).
  constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> value(before.voxels.size(), kNone);
  std::vector<int> vectorOf(before.voxels.size(), -1);
  const bool measurable = !out.change.vectors.empty();
  for (std::size_t c = 0; c < out.change.vectors.size(); ++c) {
    const ChangeVector& v = out.change.vectors[c];
    const glm::dvec3 q = glm::round(g.worldToIndex(v.position));
    if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= nx || q.y >= ny || q.z >= nz) continue;
    const std::size_t n = at(int(q.x), int(q.y), int(q.z));
    value[n] = float(v.growth ? v.lengthMm : -v.lengthMm);
    vectorOf[n] = int(c);
  }
  std::vector<std::uint8_t> surfaceVoxel(before.voxels.size(), 0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!inUnion(i, j, k)) continue;
        if (inUnion(i - 1, j, k) && inUnion(i + 1, j, k) && inUnion(i, j - 1, k) && inUnion(i, j + 1, k) && inUnion(i, j, k - 1) &&
            inUnion(i, j, k + 1))
          continue;
        const std::size_t n = at(i, j, k);
        surfaceVoxel[n] = 1;
        if (measurable && before.voxels[n] && after.voxels[n]) value[n] = 0.f;
      }

  std::vector<glm::dvec3> indexPositions;
  extractSurface(before, after, indexPositions, out.triangles);
  out.positions.resize(indexPositions.size());
  out.signedMm.assign(indexPositions.size(), kNone);
  out.motion.assign(indexPositions.size(), glm::vec3(0.f));
  for (std::size_t p = 0; p < indexPositions.size(); ++p) {
    const glm::dvec3 q = indexPositions[p];
    out.positions[p] = g.indexToWorld(q);
    // The value of the nearest measured surface voxel within two voxels.
    double best = std::numeric_limits<double>::infinity();
    std::size_t found = std::size_t(-1);
    const glm::ivec3 c(glm::round(q));
    for (int k = c.z - 2; k <= c.z + 2; ++k)
      for (int j = c.y - 2; j <= c.y + 2; ++j)
        for (int i = c.x - 2; i <= c.x + 2; ++i) {
          if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) continue;
          const std::size_t n = at(i, j, k);
          if (!surfaceVoxel[n] || std::isnan(value[n])) continue;
          const glm::dvec3 d = glm::dvec3(i, j, k) - q;
          if (const double d2 = glm::dot(d, d); d2 < best) best = d2, found = n;
        }
    if (found == std::size_t(-1)) continue;
    out.signedMm[p] = value[found];
    if (vectorOf[found] >= 0) {
      const ChangeVector& v = out.change.vectors[std::size_t(vectorOf[found])];
      // The vector points from the other surface to this voxel; the surface moved along it
      // when it grew and against it when it shrank.
      out.motion[p] = glm::vec3(v.growth ? v.direction : -v.direction);
    }
  }
  out.normals = vertexNormals(out.positions, out.triangles);
  out.smoothedMm = smoothOverMesh(out.signedMm, out.triangles, 8);

  // Skeleton segments between 26-adjacent points (voxel steps: at most sqrt(3) voxels).
  const std::vector<glm::dvec3>& s = out.change.skeleton;
  const double reach = 1.01 * glm::length(g.spacing);
  for (std::size_t a = 0; a < s.size(); ++a)
    for (std::size_t b = a + 1; b < s.size(); ++b) {
      const glm::dvec3 d = glm::abs(g.worldToIndex(s[a]) - g.worldToIndex(s[b]));
      if (d.x < 1.5 && d.y < 1.5 && d.z < 1.5 && glm::length(s[a] - s[b]) <= reach) out.skeletonSegments.push_back({s[a], s[b]});
    }
  return out;
}

} // namespace tv
