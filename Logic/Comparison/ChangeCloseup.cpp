#include "Comparison/ChangeCloseup.h"

#include "Comparison/ChangeColourMap.h"
#include "Comparison/TumorViewRenderer.h"
#include "Core/Error.h"
#include "Rendering/ScreenSpace/ScreenSpacePasses.h"
#include "Rendering/VolumeRenderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace tv {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

/// World points to pixels of the camera's image (pixel centres at integers, y down).
struct Projection {
  Camera::PixelRays rays;
  /// x, y in pixels and z the view depth (mm along the viewing axis).
  glm::dvec3 operator()(const glm::dvec3& p) const {
    const glm::dvec3 d = p - rays.eye;
    const double z = glm::dot(d, rays.forward);
    const double u = glm::dot(d, rays.right) / z / (rays.tanHalf * rays.aspect), v = glm::dot(d, rays.up) / z / rays.tanHalf;
    return glm::dvec3((u + 1) * 0.5 * rays.width - 0.5, (1 - v) * 0.5 * rays.height - 0.5, z);
  }
};

void drawLine(RenderResult& image, glm::dvec2 a, glm::dvec2 b, const glm::vec3& colour) {
  const double steps = std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)));
  if (!(steps < 1e5)) return; // far off screen
  for (int s = 0; s <= int(steps); ++s) {
    const glm::dvec2 p = steps > 0 ? a + (b - a) * (double(s) / steps) : a;
    const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
    if (x >= 0 && y >= 0 && x < image.width && y < image.height) image.color[image.index(x, y)] = glm::vec4(colour, 1.f);
  }
}

/// A line with a head at `b`: two strokes of `head` pixels at ±25 degrees.
void drawArrow(RenderResult& image, glm::dvec2 a, glm::dvec2 b, const glm::vec3& colour, double head) {
  drawLine(image, a, b, colour);
  const glm::dvec2 d = b - a;
  const double length = glm::length(d);
  if (length < 1e-6) return;
  const glm::dvec2 back = -d / length * std::min(head, length);
  for (double angle : {0.436, -0.436}) {
    const glm::dvec2 r(back.x * std::cos(angle) - back.y * std::sin(angle), back.x * std::sin(angle) + back.y * std::cos(angle));
    drawLine(image, b, b + r, colour);
  }
}

} // namespace

std::optional<ChangeHover> ChangeCloseupResult::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return std::nullopt;
  const std::size_t n = image.index(x, y);
  if (!std::isfinite(image.depth[n])) return std::nullopt;
  ChangeHover h;
  h.signedMm = signedMm[n];
  h.motion = glm::dvec3(motion[n]);
  h.world = glm::dvec3(surfacePoint[n]);
  h.voxel = glm::ivec3(glm::round(grid.worldToIndex(h.world)));
  return h;
}

ChangeCloseupResult renderChangeCloseup(const ChangeCloseupRequest& r, ProgressReporter& progress) {
  if (!r.surface) throw InputError("change closeup", "no change surface");
  const ChangeSurface& s = *r.surface;
  ChangeCloseupResult out;
  out.grid = s.grid;
  out.rangeMm = r.rangeMm > 0 ? r.rangeMm : niceChangeRange(s.change.maxMm);
  RenderResult& image = out.image;
  image.allocate(r.width, r.height);
  out.signedMm.assign(image.color.size(), kNaN);
  out.motion.assign(image.color.size(), glm::vec3(0.f));
  out.surfacePoint.assign(image.color.size(), glm::vec3(0.f));

  // The shown mesh: displaced along the normal by the change in the height-map mode.
  std::vector<glm::dvec3> shown = s.positions;
  std::vector<glm::dvec3> normals = s.normals;
  if (r.heightMap) {
    for (std::size_t v = 0; v < shown.size(); ++v)
      if (std::isfinite(s.smoothedMm[v])) shown[v] += s.normals[v] * (double(s.smoothedMm[v]) * r.exaggeration);
    normals = vertexNormals(shown, s.triangles);
  }
  const Projection project{r.camera.pixelRays(r.width, r.height)};
  const glm::dvec3 eye = project.rays.eye;
  std::vector<glm::dvec3> screen(shown.size());
  tbb::parallel_for(std::size_t(0), shown.size(), [&](std::size_t v) { screen[v] = project(shown[v]); });
  const double radius2 = r.lensRadiusMm * r.lensRadiusMm;

  // Bands of rows in parallel, each rasterising every triangle that reaches it: no two
  // threads write one pixel, so the image does not depend on the scheduling.
  constexpr int kBand = 8;
  const int bands = (r.height + kBand - 1) / kBand;
  tbb::parallel_for(0, bands, [&](int band) {
    if (progress.cancelRequested()) return;
    const int yBegin = band * kBand, yEnd = std::min(r.height, yBegin + kBand);
    for (const auto& t : s.triangles) {
      const glm::dvec3 &a = screen[t[0]], &b = screen[t[1]], &c = screen[t[2]];
      if (a.z <= 0.1 || b.z <= 0.1 || c.z <= 0.1) continue; // behind or at the eye
      const int y0 = std::max(yBegin, int(std::ceil(std::min({a.y, b.y, c.y})))),
                y1 = std::min(yEnd - 1, int(std::floor(std::max({a.y, b.y, c.y}))));
      if (y0 > y1) continue;
      const int x0 = std::max(0, int(std::ceil(std::min({a.x, b.x, c.x})))),
                x1 = std::min(r.width - 1, int(std::floor(std::max({a.x, b.x, c.x}))));
      if (x0 > x1) continue;
      const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (std::abs(area) < 1e-12) continue;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double l0 = ((b.x - x) * (c.y - y) - (b.y - y) * (c.x - x)) / area;
          const double l1 = ((c.x - x) * (a.y - y) - (c.y - y) * (a.x - x)) / area;
          const double l2 = 1 - l0 - l1;
          if (l0 < 0 || l1 < 0 || l2 < 0) continue;
          // Perspective-correct weights.
          double w0 = l0 / a.z, w1 = l1 / b.z, w2 = l2 / c.z;
          const double sum = w0 + w1 + w2;
          w0 /= sum, w1 /= sum, w2 /= sum;
          const glm::dvec3 p = w0 * shown[t[0]] + w1 * shown[t[1]] + w2 * shown[t[2]];
          if (r.lensLimits && glm::dot(p - r.lensCentre, p - r.lensCentre) > radius2) continue;
          const std::size_t n = image.index(x, y);
          const float depth = float(glm::length(p - eye));
          if (!(depth < image.depth[n])) continue;
          image.depth[n] = depth;
          image.firstHit[n] = glm::vec3(p);
          out.surfacePoint[n] = glm::vec3(w0 * s.positions[t[0]] + w1 * s.positions[t[1]] + w2 * s.positions[t[2]]);
          const float m0 = s.signedMm[t[0]], m1 = s.signedMm[t[1]], m2 = s.signedMm[t[2]];
          out.signedMm[n] = float(w0 * m0 + w1 * m1 + w2 * m2); // NaN when any corner is unmeasured
          const glm::vec3 motion = float(w0) * s.motion[t[0]] + float(w1) * s.motion[t[1]] + float(w2) * s.motion[t[2]];
          const float motionLength = glm::length(motion);
          out.motion[n] = motionLength > 1e-6f ? motion / motionLength : glm::vec3(0.f);
          // Headlight, two-sided: the inside of the surface, seen through the lens's cut,
          // darker than the outside.
          glm::dvec3 normal = w0 * normals[t[0]] + w1 * normals[t[1]] + w2 * normals[t[2]];
          const double normalLength = glm::length(normal);
          normal = normalLength > 0 ? normal / normalLength : glm::dvec3(0.0);
          const glm::dvec3 toEye = glm::normalize(eye - p);
          const double facing = glm::dot(normal, toEye);
          const glm::vec3 srgb = divergingColour(double(out.signedMm[n]) / out.rangeMm);
          const glm::vec3 albedo(srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b));
          const float diffuse = float(std::abs(facing));
          glm::vec3 colour = albedo * (0.25f + 0.75f * diffuse) + glm::vec3(0.12f * std::pow(diffuse, 40.f));
          if (facing < 0) colour = albedo * (0.15f + 0.3f * diffuse);
          image.color[n] = glm::vec4(colour, 1.f);
        }
    }
  });
  if (progress.cancelRequested()) throw Cancelled();

  ScreenSpaceSettings passes;
  passes.ssao = r.ssao;
  if (r.ssao) applySsao(image, passes);
  applyContours(image, passes);

  const double pixelsPerMm = 0.5 * r.height / project.rays.tanHalf / std::max(1e-6, glm::length(r.lensCentre - eye));
  auto inLens = [&](const glm::dvec3& p) { return !r.lensLimits || glm::dot(p - r.lensCentre, p - r.lensCentre) <= radius2; };
  if (r.skeleton)
    for (const auto& [a, b] : s.skeletonSegments) {
      if (!inLens(a) && !inLens(b)) continue;
      const glm::dvec3 pa = project(a), pb = project(b);
      if (pa.z > 0.1 && pb.z > 0.1) drawLine(image, glm::dvec2(pa), glm::dvec2(pb), glm::vec3(1.f, 0.85f, 0.1f));
    }
  if (r.arrows) {
    for (std::size_t k : thinArrows(s.change.vectors, r.arrowSpacingMm, r.maxArrows)) {
      const ChangeVector& v = s.change.vectors[k];
      if (v.lengthMm < 0.5 || !inLens(v.position)) continue;
      // Only arrows at a visible surface point: the one under the view's surface at v.
      const glm::dvec3 at = project(v.position);
      const int x = int(std::lround(at.x)), y = int(std::lround(at.y));
      if (at.z <= 0.1 || x < 0 || y < 0 || x >= r.width || y >= r.height) continue;
      const double tolerance = 2.0 + glm::length(s.grid.spacing) + (r.heightMap ? v.lengthMm * r.exaggeration : 0.0);
      if (!(double(image.depth[image.index(x, y)]) >= glm::length(v.position - eye) - tolerance)) continue;
      // From the first time point's surface to the second's.
      const glm::dvec3 other = v.position - v.direction * v.lengthMm;
      const glm::dvec3 from = v.growth ? other : v.position, to = v.growth ? v.position : other;
      const glm::dvec3 pa = project(from), pb = project(to);
      if (pa.z <= 0.1 || pb.z <= 0.1) continue;
      drawArrow(image, glm::dvec2(pa), glm::dvec2(pb), glm::vec3(0.02f), std::clamp(0.4 * v.lengthMm * pixelsPerMm, 3.0, 8.0));
      ++out.arrowsDrawn;
    }
  }
  drawLensRing(image, r.camera, r.lensCentre, r.lensRadiusMm);
  image.model = "change-closeup";
  return out;
}

RgbImage changeCloseupImage(const ChangeCloseupResult& result) {
  RgbImage rgb{result.image.width, result.image.height, toSrgb8(result.image)};
  drawChangeColourBar(rgb, result.rangeMm);
  return rgb;
}

} // namespace tv
