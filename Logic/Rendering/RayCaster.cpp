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
#include <cstdlib>

namespace tv {

namespace {


/// Everything a ray needs, computed once per frame.
struct FrameSetup {
  IndexSpace space;
  std::vector<ShadingLight> lights;
  std::shared_ptr<TransferFunctionTable> stepTable; ///< alpha corrected for one full step
  double step = 0;
  float surface = 0, termination = 1;
  TransparentStart transparent; ///< of the table and its step-corrected copy
};

FrameSetup setupFrame(const RenderRequest& r, const TransferFunctionTable& table) {
  FrameSetup f;
  f.space = IndexSpace::of(*volumeGeometry(r.volume));
  f.lights = worldLights(r.lights, r.camera);
  f.stepTable = std::make_shared<TransferFunctionTable>(table);
  for (glm::vec4& e : f.stepTable->entries) e.a = correctedOpacity(e.a, float(r.rayCast.stepMm));
  f.transparent = TransparentStart({&table, f.stepTable.get()});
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
TV_INLINE RaySetup setupRay(const FrameSetup& f, const Ray& ray, const glm::dvec3& qOrigin) {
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
TV_INLINE PixelOutput castOne(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const typename Policy::Frame& shading,
                    const VolumeSampler<T>& volumeSampler, const BrickLookup& bricks, const glm::dvec3& qOrigin, const RaySetup& setup) {
  PixelOutput out;
  if (setup.span.empty()) return out;
  constexpr Filtering filtering = Policy::alwaysTrilinear ? Filtering::Trilinear : Filtering::AsRequested;
  TfClassification<T, filtering> classify(volumeSampler, *f.stepTable, *in.table, in.cells, r.rayCast.interpolation, f.transparent);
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

/// What every tile of a frame reads.
template <typename Policy, typename T>
struct FrameTiles {
  const RenderRequest& r;
  const RayCastInputs& in;
  RenderResult& result;
  const FrameSetup& frame;
  const Camera::PixelRays& rays;
  const VolumeSampler<T>& sampler;
  const BrickLookup& bricks;
  const glm::dvec3& qEye;
  const Camera::PixelRays::Rect& boxPixels;
  const typename Policy::Frame& shading;
};

/// One tile's rays; returns the samples taken. Inlined into each instruction-set variant below.
template <typename Policy, typename T>
TV_INLINE std::uint64_t castTile(const FrameTiles<Policy, T>& f, int tile) {
  const TileRect t = tileRect(tile, f.r.width, f.r.height);
  const int x0 = t.x0, y0 = t.y0, x1 = t.x1, y1 = t.y1;
  const Camera::PixelRays::Rect& box = f.boxPixels;
  if (x1 <= box.x0 || x0 >= box.x1 || y1 <= box.y0 || y0 >= box.y1) return 0; // the tile stays empty
  std::array<RaySetup, kTile * kTile> setups;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      setups[std::size_t((y - y0) * kTile + (x - x0))] = box.contains(x, y) ? setupRay(f.frame, f.rays(x, y), f.qEye) : RaySetup{};
  std::uint64_t samples = 0;
  // forEachTilePixel's order, written out: a call would be compiled once, for the baseline.
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const RaySetup& setup = setups[std::size_t((y - y0) * kTile + (x - x0))];
      const PixelOutput p = castOne<T, Policy>(f.r, f.in, f.frame, f.shading, f.sampler, f.bricks, f.qEye, setup);
      const std::size_t pixel = f.result.index(x, y);
      f.result.color[pixel] = p.color;
      f.result.depth[pixel] = p.depth;
      f.result.firstHit[pixel] = p.hit;
      samples += p.samples;
    }
  return samples;
}

template <typename Policy, typename T>
std::uint64_t castTileBaseline(const FrameTiles<Policy, T>& f, int tile) {
  return castTile(f, tile);
}

#if defined(__x86_64__) && defined(__GNUC__)
/// The same tile compiled for AVX2 and FMA, chosen at run time. The per-sample chain (cell,
/// trilinear, TF blend, 8-corner shading blend, compositing) is latency-bound, not
/// instruction-bound: VEX alone took 14 % of the instructions and no time, fused
/// multiply-adds shorten every lerp and blend of the chain (callgrind and frame times in
/// README "Speed goals"). A fused multiply-add rounds once where the baseline rounds twice: pixels
/// may differ from the baseline build's in the last bits (on the sample T1: 1 of 255 in 8 bits,
/// in 3-4 of 786432 values).
template <typename Policy, typename T>
__attribute__((target("avx2,fma"))) std::uint64_t castTileAvx2(const FrameTiles<Policy, T>& f, int tile) {
  return castTile(f, tile);
}
#endif

template <typename Policy, typename T>
void castAll(const Image<T>& volume, const RenderRequest& r, const RayCastInputs& in, RenderResult& result,
             ProgressReporter& progress) {
  result.allocate(r.width, r.height);
  const FrameSetup frame = setupFrame(r, *in.table);
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const VolumeSampler<T> sampler(volume);
  const BrickLookup bricks(in.bricks, in.brickClasses, in.brickReach);
  const glm::dvec3 qEye = frame.space.point(rays.eye); // every ray starts at the eye
  // Rays outside the box's projection miss it: they need no setup (their pixels stay empty).
  const Camera::PixelRays::Rect boxPixels = rays.bounds(volume.geometry.cornerCentres());
  const typename Policy::Frame shading = Policy::frame(ShadingSetup{r, in, frame.space, frame.lights});
  const FrameTiles<Policy, T> f{r, in, result, frame, rays, sampler, bricks, qEye, boxPixels, shading};
  std::uint64_t (*cast)(const FrameTiles<Policy, T>&, int) = castTileBaseline<Policy, T>;
#if defined(__x86_64__) && defined(__GNUC__)
  if (avx2FmaKernels()) cast = castTileAvx2<Policy, T>;
#endif
  const int tiles = tileCount(r.width, r.height);
  std::vector<std::uint64_t> tileSamples(std::size_t(tiles), 0);
  tbb::parallel_for(0, tiles, [&](int tile) {
    if (progress.cancelRequested()) return; // the remaining tiles are skipped
    tileSamples[std::size_t(tile)] = cast(f, tile);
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

bool avx2FmaKernels() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return cpu && !std::getenv("TV_RAYCAST_BASELINE");
#else
  return false;
#endif
}

} // namespace tv
