#include "Rendering/RayCaster.h"

#include "Rendering/Compositing.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/ShadingPolicies.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
#include "Rendering/RayMarch.h"
#include "Rendering/RayMarchPolicies.h"
#include "Rendering/TileOrder.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <cmath>

namespace tv {

namespace {


/// Everything a ray needs, computed once per frame.
struct FrameSetup {
  IndexSpace space;
  std::vector<ShadingLight> lights;
  std::shared_ptr<TransferFunctionTable> stepTable; ///< alpha corrected for one full step
  double step = 0;
  float surface = 0, termination = 1;
};

FrameSetup setupFrame(const RenderRequest& r, const TransferFunctionTable& table) {
  FrameSetup f;
  f.space = IndexSpace::of(*volumeGeometry(r.volume));
  f.lights = worldLights(r.lights, r.camera);
  f.stepTable = std::make_shared<TransferFunctionTable>(table);
  for (glm::vec4& e : f.stepTable->entries) e.a = correctedOpacity(e.a, float(r.rayCast.stepMm));
  f.step = r.rayCast.stepMm;
  f.surface = float(r.rayCast.surfaceOpacity);
  f.termination = float(r.rayCast.earlyTerminationOpacity);
  return f;
}

struct PixelOutput {
  glm::vec4 color{0.f};
  float depth = RenderResult::noDepth();
  glm::vec3 hit{0.f};
  std::uint64_t samples = 0;
};

/// A pixel's ray, set up in index space: q(t) = qOrigin + t qDirection, t in mm.
struct RaySetup {
  Ray ray;
  glm::dvec3 qDirection, inverse; ///< inverse: 1 / qDirection per axis (0 where 0)
  RaySpan span;                   ///< inside the volume's box
};

/// Set up apart from the march, a tile's rays at a time: their divisions and square roots
/// then overlap instead of stalling each march.
RaySetup setupRay(const FrameSetup& f, const Ray& ray, const glm::dvec3& qOrigin) {
  RaySetup s;
  s.ray = ray;
  s.qDirection = f.space.vector(ray.direction);
  s.inverse = reciprocal(s.qDirection);
  s.span = intersectBox(qOrigin, s.qDirection, s.inverse, glm::dvec3(0.0), f.space.boxHi);
  // A ray through the finite box leaves it at a finite distance; a non-finite exit means a
  // non-finite camera, whose march would never end: such a ray meets nothing.
  if (!std::isfinite(s.span.exit) || !std::isfinite(s.span.enter)) s.span = RaySpan{};
  return s;
}

/// A descriptor's shading policy (Shading/ShadingPolicy.h) as the shading policy of the march
/// core (RayMarch.h).
template <typename T, typename Policy>
struct PolicyShading {
  const typename Policy::Frame& frame;
  const VolumeSampler<T>& sampler;
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    return Policy::shade(frame, sampler, s.cell, q, s.rgb);
  }
};

/// What a frame's samples do is the Policy, fixed per frame: the march core is instantiated per
/// policy so the per-sample code carries no tests of frame constants.
template <typename T, typename Policy>
PixelOutput castOne(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const typename Policy::Frame& shading,
                    const VolumeSampler<T>& volumeSampler, const BrickLookup& bricks, const glm::dvec3& qOrigin, const RaySetup& setup) {
  PixelOutput out;
  if (setup.span.empty()) return out;
  constexpr Filtering filtering = Policy::alwaysTrilinear ? Filtering::Trilinear : Filtering::AsRequested;
  TfClassification<T, filtering> classify(volumeSampler, *f.stepTable, *in.table, in.cells, r.rayCast.interpolation);
  PolicyShading<T, Policy> shade{shading, classify.sampler};
  FrontToBack composite(setup.ray, f.surface, f.termination);
  MarchRay m;
  m.origin = qOrigin;
  m.direction = setup.qDirection;
  m.inverse = setup.inverse;
  m.enter = setup.span.enter;
  m.exit = setup.span.exit;
  m.step = f.step;
  marchRay(m, bricks, classify, shade, composite);
  out.color = composite.color;
  out.depth = composite.depth;
  out.hit = composite.hit;
  out.samples = classify.samples;
  return out;
}

template <typename Policy, typename T>
void castAll(const Image<T>& volume, const RenderRequest& r, const RayCastInputs& in, RenderResult& result,
             ProgressReporter& progress) {
  result.allocate(r.width, r.height);
  const FrameSetup frame = setupFrame(r, *in.table);
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const VolumeSampler<T> sampler(volume);
  const BrickLookup bricks(in.bricks, in.brickClasses);
  const glm::dvec3 qEye = frame.space.point(rays.eye); // every ray starts at the eye
  // Rays outside the box's projection miss it: they need no setup (their pixels stay empty).
  const Camera::PixelRays::Rect boxPixels = rays.bounds(volume.geometry.cornerCentres());
  const typename Policy::Frame shading = Policy::frame(ShadingSetup{r, in, frame.space, frame.lights});
  const int tiles = tileCount(r.width, r.height);
  std::vector<std::uint64_t> tileSamples(std::size_t(tiles), 0);
  tbb::parallel_for(0, tiles, [&](int tile) {
    if (progress.cancelRequested()) return; // the remaining tiles are skipped
    const TileRect t = tileRect(tile, r.width, r.height);
    const int x0 = t.x0, y0 = t.y0, x1 = t.x1, y1 = t.y1;
    if (x1 <= boxPixels.x0 || x0 >= boxPixels.x1 || y1 <= boxPixels.y0 || y0 >= boxPixels.y1) return; // the tile stays empty
    std::array<RaySetup, kTile * kTile> setups;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        setups[std::size_t((y - y0) * kTile + (x - x0))] = boxPixels.contains(x, y) ? setupRay(frame, rays(x, y), qEye) : RaySetup{};
    std::uint64_t samples = 0;
    forEachTilePixel(t, [&](int x, int y) {
      const RaySetup& setup = setups[std::size_t((y - y0) * kTile + (x - x0))];
      const PixelOutput p = castOne<T, Policy>(r, in, frame, shading, sampler, bricks, qEye, setup);
      const std::size_t pixel = result.index(x, y);
      result.color[pixel] = p.color;
      result.depth[pixel] = p.depth;
      result.firstHit[pixel] = p.hit;
      samples += p.samples;
    });
    tileSamples[std::size_t(tile)] = samples;
  });
  if (progress.cancelRequested()) throw Cancelled();
  result.samples = 0;
  for (std::uint64_t s : tileSamples) result.samples += s;
}

} // namespace

template <typename Policy>
void castRaysWith(const RenderRequest& r, const RayCastInputs& in, RenderResult& result, ProgressReporter& progress) {
  std::visit([&](auto* image) { castAll<Policy>(*image, r, in, result, progress); }, r.volume);
}

#define TV_INSTANTIATE_CAST(Policy) \
  template void castRaysWith<Policy>(const RenderRequest&, const RayCastInputs&, RenderResult&, ProgressReporter&);
TV_SHADING_POLICIES(TV_INSTANTIATE_CAST)
#undef TV_INSTANTIATE_CAST

void castRays(const RenderRequest& r, const RayCastInputs& in, RenderResult& result, ProgressReporter& progress) {
  modelInfo(r.model).castRays(r, in, result, progress);
}

} // namespace tv
