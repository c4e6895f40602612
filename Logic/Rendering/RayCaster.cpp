#include "Rendering/RayCaster.h"

#include "Rendering/Compositing.h"
#include "Rendering/Illumination/Models.h"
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
  glm::vec3 lightLookupOffset{0.f}; ///< index-space shift toward the light for light-volume reads
  std::array<float, sh::kCoefficients> shLight{}; ///< the frame's light in SH (spherical-harmonics model)
  glm::vec3 shLightColor{1.f};
  float gridLookupDistance = 0.f; ///< mm, one spacing of the SH or AO grid
  bool phong = false;             ///< Blinn-Phong per sample (else unshaded, or SH / AO grids)
  double step = 0, inverseStep = 0;
  float surface = 0, termination = 1;
};

FrameSetup setupFrame(const RenderRequest& r, const TransferFunctionTable& table) {
  FrameSetup f;
  f.space = IndexSpace::of(*volumeGeometry(r.volume));
  f.lights = worldLights(r.lights, r.camera);
  if (!f.lights.empty()) {
    // Read the light volume one light-volume voxel toward the light: a surface sample then
    // reads the light that reaches the surface, not the light already dimmed by the surface.
    const glm::dvec3 toLight = f.space.vector(glm::dvec3(f.lights.front().toLight));
    const double longest = std::max({std::abs(toLight.x), std::abs(toLight.y), std::abs(toLight.z)});
    if (longest > 0) f.lightLookupOffset = glm::vec3(toLight / longest / std::max(1e-3, r.shadowVolume.resolutionScale));
  }
  if (r.model == IlluminationModel::SphericalHarmonics && !f.lights.empty()) {
    f.shLight = shLightCoefficients(glm::dvec3(f.lights.front().toLight), r.sphericalHarmonics, r.phong.ambient);
    f.shLightColor = f.lights.front().color;
  }
  const Geometry& g = *volumeGeometry(r.volume);
  const double gridScale = r.model == IlluminationModel::SphericalHarmonics ? r.sphericalHarmonics.resolutionScale
                                                                           : r.ambientOcclusion.resolutionScale;
  f.gridLookupDistance = float(std::min({g.spacing[0], g.spacing[1], g.spacing[2]}) / std::clamp(gridScale, 0.01, 1.0));
  f.stepTable = std::make_shared<TransferFunctionTable>(table);
  for (glm::vec4& e : f.stepTable->entries) e.a = correctedOpacity(e.a, float(r.rayCast.stepMm));
  f.phong = modelInfo(r.model).normals;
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

/// What a frame's samples do, fixed per frame: the ray loop is instantiated per case so the
/// per-sample code carries no tests of frame constants.
enum class SampleKind { Unshaded, PhongCachedNormals, Other };

template <typename T, SampleKind Kind>
PixelOutput castOne(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const VolumeSampler<T>& volumeSampler,
                    const BrickLookup& bricks, const glm::dvec3& qOrigin, const RaySetup& setup) {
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
    const float value = Kind != SampleKind::Other || trilinear ? sampler.trilinearAt(cell) : sampler.nearestAt(cell);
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
    glm::vec3 rgb(classified);
    if constexpr (Kind == SampleKind::Unshaded) {
    } else if constexpr (Kind == SampleKind::PhongCachedNormals) {
      const std::uint16_t* codes = in.normals->codes.data() + cell.base;
      rgb = in.shading->shade(rgb, cell, [codes](std::size_t offset) { return codes[offset]; }, glm::vec3(1.f));
    } else if (f.phong) {
      const glm::vec3 reaching = in.lightVolume ? in.lightVolume->at(q + f.lightLookupOffset) : glm::vec3(1.f);
      if (in.normals) {
        const std::uint16_t* codes = in.normals->codes.data() + cell.base;
        rgb = in.shading->shade(rgb, cell, [codes](std::size_t offset) { return codes[offset]; }, reaching);
      } else { // no normal volume (memory): the same codes, computed per corner
        rgb = in.shading->shade(rgb, cell, [&](std::size_t offset) { return voxelNormalCode(sampler, f.space.indexGradientToWorld, cell.base + offset); },
                                reaching);
      }
    } else if (in.shVolume || in.aoHistograms || in.shMaterials) {
      // Read the coarse grid one grid spacing outside the surface: a grid point inside the
      // material sees no light, and would darken the surface between grid points.
      const glm::vec3 g = in.gradients ? in.gradients->trilinearAt(cell) : opacityGradient(sampler, *in.table, q, r.rayCast.interpolation);
      const glm::vec3 world = f.space.indexGradientToWorld * g;
      const float norm = glm::length(world);
      const glm::vec3 lookup = norm > 1e-6f ? q - f.gridLookupDistance * glm::vec3(f.space.vector(glm::dvec3(world / norm))) : q;
      if (in.shMaterials) rgb = in.shMaterials->shade(rgb, value, q, world, glm::vec3(ray.direction));
      else if (in.shVolume) rgb *= f.shLightColor * std::max(0.f, in.shVolume->dot(lookup, f.shLight.data()));
      else rgb *= in.aoHistograms->visibility(lookup, *in.aoTable);
    }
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

template <typename T>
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
  const bool trilinear = r.rayCast.interpolation == Interpolation::Trilinear, plain = !in.lightVolume && !in.shVolume && !in.aoHistograms && !in.shMaterials;
  const SampleKind kind = !trilinear || !plain ? SampleKind::Other
                          : !frame.phong       ? SampleKind::Unshaded
                          : in.normals         ? SampleKind::PhongCachedNormals
                                               : SampleKind::Other;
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
        const PixelOutput p = kind == SampleKind::Unshaded ? castOne<T, SampleKind::Unshaded>(r, in, frame, sampler, bricks, qEye, setup)
                              : kind == SampleKind::PhongCachedNormals
                                  ? castOne<T, SampleKind::PhongCachedNormals>(r, in, frame, sampler, bricks, qEye, setup)
                                  : castOne<T, SampleKind::Other>(r, in, frame, sampler, bricks, qEye, setup);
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

void castRays(const RenderRequest& r, const RayCastInputs& in, RenderResult& result, ProgressReporter& progress) {
  std::visit([&](auto* image) { castAll(*image, r, in, result, progress); }, r.volume);
}

} // namespace tv
