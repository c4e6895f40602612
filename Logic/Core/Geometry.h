#pragma once
/// Geometry of a voxel grid in LPS world millimetres, as ITK and DICOM use it:
///   world = origin + direction * (spacing ⊙ ijk)
/// `direction` columns are the image axes (i, j, k) as unit vectors in LPS.
#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <string>

namespace tv {

struct Geometry {
  std::array<std::size_t, 3> size{{0, 0, 0}};
  glm::dvec3 origin{0.0};
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};

  std::size_t voxelCount() const { return size[0] * size[1] * size[2]; }
  glm::dvec3 indexToWorld(const glm::dvec3& ijk) const {
    return origin + direction * (spacing * ijk);
  }
  glm::dvec3 worldToIndex(const glm::dvec3& world) const {
    return (glm::inverse(direction) * (world - origin)) / spacing;
  }
  /// Same size, and origin/spacing/direction within `tolerance` (mm, resp. unitless).
  bool sameGrid(const Geometry& other, double tolerance = 1e-4) const;
  /// Physical extent of the grid along each axis, voxel centre to voxel centre (mm).
  glm::dvec3 extent() const;
  /// World position of the grid's centre: halfway between the first and the last voxel centre.
  glm::dvec3 centre() const {
    return indexToWorld(glm::dvec3(double(size[0] - 1), double(size[1] - 1), double(size[2] - 1)) * 0.5);
  }
  /// World positions of the 8 corner voxels' centres; corner c takes the last index on axis a
  /// when bit a of c is set.
  std::array<glm::dvec3, 8> cornerCentres() const {
    std::array<glm::dvec3, 8> corners;
    for (int c = 0; c < 8; ++c)
      corners[std::size_t(c)] = indexToWorld(glm::dvec3(c & 1 ? double(size[0] - 1) : 0.0, c & 2 ? double(size[1] - 1) : 0.0,
                                                        c & 4 ? double(size[2] - 1) : 0.0));
    return corners;
  }
};

std::string describe(const Geometry& geometry);

} // namespace tv
