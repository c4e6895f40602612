#include "Rendering/RayCaster.h"

#include "Rendering/Compositing.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/ShadingPolicies.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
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

constexpr int kTile = 16;

/// Everything a ray needs, computed once per frame.
struct FrameSetup {
  IndexSpace space;
  std::vector<ShadingLight> lights;
  std::shared_ptr<TransferFunctionTable> stepTable; ///< alpha corrected for one full step
  double step = 0, inverseStep = 0;
  float surface = 0, termination = 1;
};

FrameSetup setupFrame(const RenderRequest& r, const TransferFunctionTable& table) {
  FrameSetup f;
  f.space = IndexSpace::of(*volumeGeometry(r.volume));
  f.lights = worldLights(r.lights, r.camera);
  f.stepTable = std::make_shared<TransferFunctionTable>(table);
  for (glm::vec4& e : f.stepTable->entries) e.a = correctedOpacity(e.a, float(r.rayCast.stepMm));
  f.step = r.rayCast.stepMm;
  f.inverseStep = 1.0 / f.step;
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

/// What a frame's samples do is the Policy (Shading/ShadingPolicy.h), fixed per frame: the ray
/// loop is instantiated per policy so the per-sample code carries no tests of frame constants.
template <typename T, typename Policy>
PixelOutput castOne(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const typename Policy::Frame& shading,
                    const VolumeSampler<T>& volumeSampler, const BrickLookup& bricks, const glm::dvec3& qOrigin, const RaySetup& setup) {
  PixelOutput out;
  const RaySpan& span = setup.span;
  if (span.empty()) return out;
  const Ray& ray = setup.ray;
  const glm::dvec3& qDirection = setup.qDirection;
  const double step = f.step;
  const TransferFunctionTable::View stepTable(*f.stepTable), table(*in.table);
  const std::uint64_t* cellBits = in.cells ? in.cells->bits.data() : nullptr;
  const VolumeSampler<T> sampler = volumeSampler; // by value: its numbers stay in registers
  const bool trilinear = r.rayCast.interpolation == Interpolation::Trilinear;
  SampleLeaper leap(bricks, qOrigin, setup.inverse, span.enter, span.exit, step);

  // Sample k stands for the segment [enter + k step, + step) and is taken at its middle.
  // Samples 0 .. whole-1 are whole steps; sample `whole`, when it starts before the exit, is
  // shortened to the exit so slabs integrate exactly for any step.
  auto isWhole = [&](std::int64_t k) { return span.exit - (span.enter + double(k) * step) >= step; };
  std::int64_t whole = std::int64_t((span.exit - span.enter) * f.inverseStep);
  while (whole > 0 && !isWhole(whole - 1)) --whole;
  while (isWhole(whole)) ++whole;
  const bool shortened = span.enter + double(whole) * step < span.exit;
  // Whole-step positions as start + k * stride in float (one multiply-add per axis, no
  // accumulated error); positions come from k, so leaping over empty space leaves the
  // remaining samples exactly where they would be without it.
  const glm::vec3 firstSample(qOrigin + qDirection * (span.enter + 0.5 * step)), stride(qDirection * step);
  // Classifies, shades and composites one sample; true when the ray is done.
  auto sampleAt = [&](const glm::vec3& q, double t, double length, bool wholeStep) TV_INLINE_LAMBDA {
    const auto index = sampler.cellIndexInside(q);
    if (cellBits && !CellOccupancy::visible(cellBits, index.base)) return false; // air: zero opacity for certain
    const GridCell cell = sampler.cellAt(index, q);
    const float value = Policy::alwaysTrilinear || trilinear ? sampler.trilinearAt(cell) : sampler.nearestAt(cell);
    ++out.samples;
    // Whole steps read opacity already corrected for the step; only the last, shortened
    // segment pays for the exact correction.
    glm::vec4 classified;
    float alpha;
    if (wholeStep) {
      classified = stepTable.lookup(value);
      alpha = classified.a;
    } else {
      classified = table.lookup(value);
      alpha = correctedOpacity(classified.a, float(length));
    }
    if (!(alpha > 0.f)) return false;
    const glm::vec3 rgb = Policy::shade(shading, sampler, cell, q, glm::vec3(classified));
    const float before = out.color.a;
    compositeFrontToBack(out.color, rgb, alpha);
    if (before < f.surface && out.color.a >= f.surface) {
      out.depth = float(t + 0.5 * length);
      out.hit = glm::vec3(ray.origin + ray.direction * (t + 0.5 * length));
    }
    return out.color.a >= f.termination;
  };

  // A region at a time: empty ones are leaped over, visible ones sampled in a tight loop.
  std::int64_t k = 0, visibleUntil = 0;
  while (k < whole) {
    const SampleLeaper::Span region = leap.span(k, firstSample + stride * float(k));
    if (region.empty) {
      k = region.next;
      continue;
    }
    visibleUntil = region.next;
    const std::int64_t end = std::min(region.next, whole);
    for (; k < end; ++k)
      if (sampleAt(firstSample + stride * float(k), span.enter + double(k) * step, step, true)) return out;
  }
  if (shortened && k == whole) {
    const double t = span.enter + double(k) * step, length = span.exit - t;
    const glm::vec3 q(qOrigin + qDirection * (t + 0.5 * length));
    if (k < visibleUntil || !leap.span(k, q).empty) sampleAt(q, t, length, false);
  }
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
  const int tilesX = (r.width + kTile - 1) / kTile, tilesY = (r.height + kTile - 1) / kTile;
  std::vector<std::uint64_t> tileSamples(std::size_t(tilesX * tilesY), 0);
  tbb::parallel_for(0, tilesX * tilesY, [&](int tile) {
    if (progress.cancelRequested()) return; // the remaining tiles are skipped
    const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
    const int x1 = std::min(x0 + kTile, r.width), y1 = std::min(y0 + kTile, r.height);
    if (x1 <= boxPixels.x0 || x0 >= boxPixels.x1 || y1 <= boxPixels.y0 || y0 >= boxPixels.y1) return; // the tile stays empty
    std::array<RaySetup, kTile * kTile> setups;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        setups[std::size_t((y - y0) * kTile + (x - x0))] = boxPixels.contains(x, y) ? setupRay(frame, rays(x, y), qEye) : RaySetup{};
    std::uint64_t samples = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const RaySetup& setup = setups[std::size_t((y - y0) * kTile + (x - x0))];
        const PixelOutput p = castOne<T, Policy>(r, in, frame, shading, sampler, bricks, qEye, setup);
        const std::size_t n = result.index(x, y);
        result.color[n] = p.color;
        result.depth[n] = p.depth;
        result.firstHit[n] = p.hit;
        samples += p.samples;
      }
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
