#pragma once
/// The volume's continuous index space seen from the world: every pass that marches rays or
/// propagates light through voxels converts world points and directions with this.
#include "Core/Geometry.h"

#include <glm/glm.hpp>

namespace tv {

struct IndexSpace {
  glm::dmat3 worldToIndex{1.0}; ///< spacing^-1 direction^-1
  glm::dvec3 origin{0.0};
  glm::mat3 indexGradientToWorld{1.f}; ///< transpose(worldToIndex): index-space gradients to world
  glm::dvec3 boxHi{0.0};               ///< the last voxel centre; the box is [0, boxHi]

  static IndexSpace of(const Geometry& g) {
    IndexSpace s;
    glm::dmat3 inverseSpacing(1.0);
    for (int a = 0; a < 3; ++a) inverseSpacing[a][a] = 1.0 / g.spacing[a];
    s.worldToIndex = inverseSpacing * glm::inverse(g.direction);
    s.origin = g.origin;
    s.indexGradientToWorld = glm::mat3(glm::transpose(s.worldToIndex));
    s.boxHi = glm::dvec3(double(g.size[0] - 1), double(g.size[1] - 1), double(g.size[2] - 1));
    return s;
  }
  glm::dvec3 point(const glm::dvec3& world) const { return worldToIndex * (world - origin); }
  glm::dvec3 vector(const glm::dvec3& world) const { return worldToIndex * world; }
};

} // namespace tv
