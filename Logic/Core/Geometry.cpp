#include "Core/Geometry.h"

#include <cmath>
#include <sstream>

namespace tv {

bool Geometry::sameGrid(const Geometry& other, double tolerance) const {
  if (size != other.size) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(origin[a] - other.origin[a]) > tolerance) return false;
    if (std::abs(spacing[a] - other.spacing[a]) > tolerance) return false;
    for (int b = 0; b < 3; ++b)
      if (std::abs(direction[a][b] - other.direction[a][b]) > tolerance) return false;
  }
  return true;
}

glm::dvec3 Geometry::extent() const {
  glm::dvec3 e;
  for (int a = 0; a < 3; ++a) e[a] = spacing[a] * (size[a] > 0 ? double(size[a] - 1) : 0.0);
  return e;
}

std::string describe(const Geometry& g) {
  std::ostringstream out;
  out << g.size[0] << "x" << g.size[1] << "x" << g.size[2] << " voxels of " << g.spacing.x << "x"
      << g.spacing.y << "x" << g.spacing.z << " mm";
  return out.str();
}

} // namespace tv
