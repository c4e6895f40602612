#include "Comparison/SliceImage.h"

#include "Core/Error.h"
#include "Slicing/SliceColours.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tv {

namespace {

/// Whether pixel (u, v) holds `bits` and one of its four neighbours does not (outside the
/// image counts as not): the outline of a mask, one pixel wide, inside the mask.
bool onOutline(const std::vector<std::uint8_t>& labels, int width, int height, int u, int v, int bits) {
  auto has = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height && (labels[std::size_t(y) * std::size_t(width) + std::size_t(x)] & bits) == bits;
  };
  if (!has(u, v)) return false;
  return !has(u - 1, v) || !has(u + 1, v) || !has(u, v - 1) || !has(u, v + 1);
}

/// The overlap code of pixel (u, v) differs from a neighbour's (the outline of each region).
bool onRegionOutline(const std::vector<std::uint8_t>& labels, int width, int height, int u, int v, int shift) {
  auto code = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height ? (labels[std::size_t(y) * std::size_t(width) + std::size_t(x)] >> shift) & 7 : 0;
  };
  const int c = code(u, v);
  return c && (code(u - 1, v) != c || code(u + 1, v) != c || code(u, v - 1) != c || code(u, v + 1) != c);
}

} // namespace

SliceResult renderSlice(const SliceRequest& r) {
  if (!r.background) throw InputError("slice view", "no background volume");
  SliceResult result;
  result.grid = patientSliceGrid(r.frame ? *r.frame : r.background->geometry, r.axis, r.through, r.pixelSpacing, r.longSide);
  const PatientSliceGrid& grid = result.grid;
  const std::vector<float> values = resliceValues(*r.background, grid, r.interpolation, r.backgroundTransform);
  const std::vector<float> fused = r.fusion ? resliceValues(*r.fusion, grid, r.interpolation, r.fusionTransform) : std::vector<float>();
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
  const float lo = float(r.windowLo), scale = float(1.0 / std::max(1e-12, r.windowHi - r.windowLo));
  const float fusionLo = float(r.fusionLo), fusionScale = float(1.0 / std::max(1e-12, r.fusionHi - r.fusionLo));
  const float fusionOpacity = float(std::clamp(r.fusionOpacity, 0.0, 1.0));
  const float opacity = float(std::clamp(r.maskOpacity, 0.0, 1.0));
  const int shift = 3 * r.timePoint;
  const int changeBits = r.changeMask & 7;
  const glm::vec3 changeColour = overlapColour(changeBits);
  // The lens circle: |d - radius| <= half a pixel, compared squared (no root per pixel).
  const double half = 0.5 * grid.pixelSpacing;
  const double inner = std::max(0.0, r.lensRadiusMm - half), outer = r.lensRadiusMm + half;
  const int w = grid.width, h = grid.height;
  // Rows in parallel: a 2D view update must stay a few ms at 512 x 512 while scrolling.
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v != rows.end(); ++v)
      for (int u = 0; u < w; ++u) {
        const std::size_t n = std::size_t(v) * std::size_t(w) + std::size_t(u);
        // Outside the volume stays black (NaN fails the test).
        glm::vec3 c(std::isfinite(values[n]) ? std::clamp((values[n] - lo) * scale, 0.f, 1.f) : 0.f);
        // Below the fusion window's low end the PET is transparent (the clinical "threshold"):
        // the anatomy stays readable where there is no uptake of interest.
        if (r.fusion && fused[n] > fusionLo) c = glm::mix(c, hotColour((fused[n] - fusionLo) * fusionScale), fusionOpacity);
        if (r.index) {
          const int code = (labels[n] >> shift) & 7;
          if (code) {
            if (!r.maskContours) c = glm::mix(c, overlapColour(code), opacity);
            else if (onRegionOutline(labels, w, h, u, v, shift)) c = overlapColour(code);
          }
          if (changeBits) {
            if (onOutline(labels, w, h, u, v, changeBits)) c = changeColour;
            // Dashes of 4 pixels along any axis-aligned run of the outline.
            if (((u + v) / 4) % 2 == 0 && onOutline(labels, w, h, u, v, changeBits << 3)) c = glm::mix(changeColour, glm::vec3(1.f), 0.5f);
          }
        }
        if (r.lensRadiusMm > 0) {
          const glm::dvec3 d = grid.pixelToWorld(u, v) - r.lensCentre;
          const double d2 = glm::dot(d, d);
          if (d2 >= inner * inner && d2 <= outer * outer) c = glm::vec3(1.f, 0.f, 0.f);
        }
        for (int k = 0; k < 3; ++k) out.rgb[n * 3 + std::size_t(k)] = std::uint8_t(std::clamp(c[k], 0.f, 1.f) * 255.f + 0.5f);
      }
  });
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
