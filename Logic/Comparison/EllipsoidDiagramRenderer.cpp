#include "Comparison/EllipsoidDiagramRenderer.h"

#include "Comparison/ComparisonState.h"
#include "Comparison/TumorViewRenderer.h"
#include "Rendering/Compositing.h"
#include "Rendering/ScreenSpace/ScreenSpacePasses.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {

/// World -> unit-sphere coordinates of an ellipsoid: u = diag(1/r) A^T (x - c).
glm::dvec3 toUnit(const Ellipsoid& e, const glm::dvec3& v) {
  const glm::dvec3 local = glm::transpose(e.axes) * v;
  return local / glm::max(e.radii, glm::dvec3(1e-9));
}

struct SurfaceHit {
  double t = 0;
  std::size_t item = 0;
};

/// Headlight Phong: the light sits at the eye, so diffuse and specular both follow n.v.
glm::vec3 shadeHeadlight(const glm::vec3& colour, const glm::dvec3& normal, const glm::dvec3& toEye) {
  const float nv = float(std::max(0.0, glm::dot(normal, toEye)));
  return colour * (0.25f + 0.75f * nv) + glm::vec3(0.3f * std::pow(nv, 30.f));
}

} // namespace

double defaultEllipsoidOpacity(int mask) { return mask == 2 ? 0.3 : mask == 1 ? 0.5 : 0.6; }

std::optional<EllipsoidSpan> intersectEllipsoid(const Ellipsoid& e, const Ray& ray) {
  // |u0 + t ud|^2 = 1 in the unit sphere's coordinates, t still in world mm.
  const glm::dvec3 u0 = toUnit(e, ray.origin - e.center), ud = toUnit(e, ray.direction);
  const double a = glm::dot(ud, ud), b = glm::dot(u0, ud), c = glm::dot(u0, u0) - 1.0;
  const double discriminant = b * b - a * c;
  if (!(a > 0) || discriminant < 0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  // The numerically stable pair of roots (no cancellation between -b and root).
  const double q = b > 0 ? -(b + root) : -(b - root);
  double t0 = q / a, t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return EllipsoidSpan{t0, t1};
}

glm::dvec3 ellipsoidNormal(const Ellipsoid& e, const glm::dvec3& point) {
  // Gradient of |diag(1/r) A^T (x - c)|^2: A diag(1/r^2) A^T (x - c).
  const glm::dvec3 local = glm::transpose(e.axes) * (point - e.center);
  const glm::dvec3 r = glm::max(e.radii, glm::dvec3(1e-9));
  return glm::normalize(e.axes * (local / (r * r)));
}

RenderResult renderEllipsoidDiagram(const EllipsoidDiagramRequest& r, ProgressReporter& progress) {
  RenderResult result;
  result.allocate(std::max(1, r.width), std::max(1, r.height));
  const Camera::PixelRays rays = r.camera.pixelRays(result.width, result.height);
  const double lens2 = r.lensRadiusMm * r.lensRadiusMm;
  const glm::vec3 outsideGrey(0.55f);
  // Each ellipsoid's pixels: the projection of the box around it (its 8 corners), so a
  // pixel tests only the ellipsoids that may cover it.
  std::vector<Camera::PixelRays::Rect> covers;
  for (const EllipsoidDiagramItem& item : r.ellipsoids) {
    std::vector<glm::dvec3> corners;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 sign(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
      corners.push_back(item.ellipsoid.center + item.ellipsoid.axes * (sign * item.ellipsoid.radii));
    }
    covers.push_back(rays.bounds(corners));
  }
  tbb::parallel_for(0, result.height, [&](int y) {
    if (progress.cancelRequested()) return;
    std::vector<SurfaceHit> hits;
    for (int x = 0; x < result.width; ++x) {
      const Ray ray = rays(x, y);
      hits.clear();
      // Front surfaces only: each ellipsoid reads as one veil of its opacity, and one nested
      // inside another still shows through the outer one's front.
      for (std::size_t i = 0; i < r.ellipsoids.size(); ++i) {
        if (!covers[i].contains(x, y)) continue;
        if (auto span = intersectEllipsoid(r.ellipsoids[i].ellipsoid, ray); span && span->enter > 0) hits.push_back({span->enter, i});
      }
      if (hits.empty()) continue;
      std::sort(hits.begin(), hits.end(), [](const SurfaceHit& a, const SurfaceHit& b) { return a.t < b.t; });
      const std::size_t n = result.index(x, y);
      glm::vec4 c(0.f);
      for (const SurfaceHit& h : hits) {
        const EllipsoidDiagramItem& item = r.ellipsoids[h.item];
        const glm::dvec3 p = ray.origin + ray.direction * h.t;
        const bool inLens = r.lensRadiusMm <= 0 || glm::dot(p - r.lensCentre, p - r.lensCentre) <= lens2;
        const glm::vec3 colour = inLens ? overlapColour(item.mask) : outsideGrey;
        compositeFrontToBack(c, shadeHeadlight(colour, ellipsoidNormal(item.ellipsoid, p), -ray.direction),
                             float(std::clamp(item.opacity, 0.0, 1.0)));
        if (c.a >= 0.995f) break;
      }
      result.color[n] = c;
      result.depth[n] = float(hits.front().t);
      result.firstHit[n] = glm::vec3(ray.origin + ray.direction * hits.front().t);
    }
  });
  if (progress.cancelRequested()) throw Cancelled();
  if (r.ssao) {
    ScreenSpaceSettings s;
    s.ssao = true;
    s.ssaoRadiusPx = r.ssaoRadiusPx > 0 ? r.ssaoRadiusPx : std::max(3.0, 0.04 * std::min(result.width, result.height));
    s.ssaoSamples = 24;
    applySsao(result, s);
  }
  if (r.lensRing && r.lensRadiusMm > 0) drawLensRing(result, r.camera, r.lensCentre, r.lensRadiusMm);
  result.model = "ellipsoid-diagram";
  return result;
}

} // namespace tv
