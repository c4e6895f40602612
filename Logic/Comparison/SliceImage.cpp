#include "Comparison/SliceImage.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
/// The two in-plane axes of a slice: u, then v (drawn upward when it is k).
std::pair<int, int> planeAxes(SliceAxis axis) {
  switch (axis) {
  case SliceAxis::Axial: return {0, 1};
  case SliceAxis::Coronal: return {0, 2};
  default: return {1, 2};
  }
}
} // namespace

glm::ivec3 sliceVoxel(const SliceRequest& r, int u, int v) {
  const auto& n = r.context->geometry.size;
  const auto [ua, va] = planeAxes(r.axis);
  glm::ivec3 p(0);
  p[int(r.axis)] = r.slice;
  p[ua] = u;
  p[va] = va == 2 ? int(n[2]) - 1 - v : v;
  return p;
}

RgbImage renderSlice(const SliceRequest& r) {
  if (!r.context) throw InputError("slice view", "no context volume");
  const Geometry& g = r.context->geometry;
  const int axis = int(r.axis);
  if (r.slice < 0 || r.slice >= int(g.size[std::size_t(axis)]))
    throw InputError("slice view", "slice " + std::to_string(r.slice) + " outside 0.." + std::to_string(int(g.size[std::size_t(axis)]) - 1));
  if (r.index && r.index->geometry.size != g.size) throw InputError("slice view", "the tumor index is not on the context volume's grid");
  const auto [ua, va] = planeAxes(r.axis);
  RgbImage out{int(g.size[std::size_t(ua)]), int(g.size[std::size_t(va)]), {}};
  out.rgb.assign(std::size_t(out.width) * std::size_t(out.height) * 3, 0);
  const double window = std::max(1e-12, r.windowHi - r.windowLo);
  const double pixel = std::max(g.spacing[std::size_t(ua)], g.spacing[std::size_t(va)]);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      const glm::ivec3 p = sliceVoxel(r, u, v);
      const std::size_t voxel = std::size_t(p.x) + g.size[0] * (std::size_t(p.y) + g.size[1] * std::size_t(p.z));
      glm::vec3 c(float(std::clamp((double(r.context->voxels[voxel]) - r.windowLo) / window, 0.0, 1.0)));
      if (r.index) {
        const int code = (r.index->voxels[voxel] >> (3 * r.timePoint)) & 7;
        if (code) c = glm::mix(c, overlapColour(code), float(r.maskOpacity));
      }
      if (r.lensRadiusMm > 0) {
        const double d = glm::length(g.indexToWorld(glm::dvec3(p)) - r.lensCentre);
        if (std::abs(d - r.lensRadiusMm) <= 0.5 * pixel) c = glm::vec3(1.f, 0.f, 0.f);
      }
      std::uint8_t* px = &out.rgb[(std::size_t(v) * std::size_t(out.width) + std::size_t(u)) * 3];
      for (int k = 0; k < 3; ++k) px[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.f, 1.f) * 255.f));
    }
  return out;
}

glm::ivec3 slicesThrough(const Geometry& g, const glm::dvec3& world) {
  const glm::dvec3 q = g.worldToIndex(world);
  glm::ivec3 p;
  for (int a = 0; a < 3; ++a) p[a] = std::clamp(int(std::lround(q[a])), 0, int(g.size[std::size_t(a)]) - 1);
  return p;
}

} // namespace tv
