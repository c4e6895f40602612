#include "Comparison/SliceImage.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tv {

SliceResult renderSlice(const SliceRequest& r) {
  if (!r.background) throw InputError("slice view", "no background volume");
  SliceResult result;
  result.grid = patientSliceGrid(r.background->geometry, r.axis, r.through, r.pixelSpacing, r.longSide);
  const PatientSliceGrid& grid = result.grid;
  const std::vector<float> values = resliceValues(*r.background, grid, r.interpolation);
  const std::vector<std::uint8_t> labels = r.index ? resliceLabels(*r.index, grid) : std::vector<std::uint8_t>();
  result.valueMin = std::numeric_limits<float>::quiet_NaN();
  result.valueMax = std::numeric_limits<float>::quiet_NaN();
  for (float v : values)
    if (std::isfinite(v)) {
      result.valueMin = std::isnan(result.valueMin) ? v : std::min(result.valueMin, v);
      result.valueMax = std::isnan(result.valueMax) ? v : std::max(result.valueMax, v);
    }
  RgbImage& out = result.image;
  out.width = grid.width;
  out.height = grid.height;
  out.rgb.assign(values.size() * 3, 0);
  const double window = std::max(1e-12, r.windowHi - r.windowLo);
  for (int v = 0; v < grid.height; ++v)
    for (int u = 0; u < grid.width; ++u) {
      const std::size_t n = std::size_t(v) * std::size_t(grid.width) + std::size_t(u);
      // Outside the volume stays black (NaN compares false, so the clamp cannot hide it).
      glm::vec3 c(std::isfinite(values[n]) ? float(std::clamp((double(values[n]) - r.windowLo) / window, 0.0, 1.0)) : 0.f);
      if (r.index) {
        const int code = (labels[n] >> (3 * r.timePoint)) & 7;
        if (code) c = glm::mix(c, overlapColour(code), float(r.maskOpacity));
      }
      if (r.lensRadiusMm > 0) {
        const double d = glm::length(grid.pixelToWorld(u, v) - r.lensCentre);
        if (std::abs(d - r.lensRadiusMm) <= 0.5 * grid.pixelSpacing) c = glm::vec3(1.f, 0.f, 0.f);
      }
      for (int k = 0; k < 3; ++k) out.rgb[n * 3 + std::size_t(k)] = std::uint8_t(std::lround(std::clamp(c[k], 0.f, 1.f) * 255.f));
    }
  result.annotation = annotateSlice(grid);
  if (r.annotate) drawSliceAnnotation(out, result.annotation);
  return result;
}

glm::ivec3 slicesThrough(const Geometry& g, const glm::dvec3& world) {
  const glm::dvec3 q = g.worldToIndex(world);
  glm::ivec3 p;
  for (int a = 0; a < 3; ++a) p[a] = std::clamp(int(std::lround(q[a])), 0, int(g.size[std::size_t(a)]) - 1);
  return p;
}

} // namespace tv
