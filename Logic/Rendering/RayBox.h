#pragma once
/// Entry and exit of a ray through an axis-aligned box [lo, hi] (the slab method), robust
/// for rays parallel to a face, grazing edges and corners, and origins inside the box.
#include <glm/glm.hpp>

#include <algorithm>
#include <limits>

namespace tv {

struct RaySpan {
  double enter = 0, exit = -1; ///< ray parameters; empty when exit < enter
  bool empty() const { return !(exit >= enter); }
};

/// `inverse` holds 1 / direction per axis (any value where the direction is 0): ray setups
/// that need the reciprocals anyway compute them once.
inline RaySpan intersectBox(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& inverse, const glm::dvec3& lo,
                            const glm::dvec3& hi) {
  RaySpan span{0.0, std::numeric_limits<double>::infinity()};
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) {
      // Parallel to this slab: inside it (boundary included) or a miss.
      if (origin[a] < lo[a] || origin[a] > hi[a]) return RaySpan{0.0, -1.0};
      continue;
    }
    double t0 = (lo[a] - origin[a]) * inverse[a], t1 = (hi[a] - origin[a]) * inverse[a];
    if (t0 > t1) std::swap(t0, t1);
    span.enter = std::max(span.enter, t0);
    span.exit = std::min(span.exit, t1);
    if (span.exit < span.enter) return RaySpan{0.0, -1.0};
  }
  return span;
}

/// 1 / direction per axis, 0 where the direction is 0.
inline glm::dvec3 reciprocal(const glm::dvec3& direction) {
  glm::dvec3 r(0.0);
  for (int a = 0; a < 3; ++a)
    if (direction[a] != 0.0) r[a] = 1.0 / direction[a];
  return r;
}

inline RaySpan intersectBox(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& lo, const glm::dvec3& hi) {
  return intersectBox(origin, direction, reciprocal(direction), lo, hi);
}

} // namespace tv
