#include "Rendering/RayCaster.h"

#include "Rendering/Compositing.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
#include "Rendering/RayMarch.h"
#include "Rendering/RayMarchPolicies.h"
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
  double step = 0;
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
/// per-sample code carries no tests of frame constants. Each kind is a shading policy of the
/// march core (RayMarch.h) through ShadingFor below.
enum class SampleKind { Unshaded, PhongCachedNormals, Other };

/// Every other model, chosen per sample from the frame's inputs: Blinn-Phong with a light
/// volume or normals computed per corner, the SH volume, the AO histograms, or none.
template <typename T>
struct ModelShading {
  const RenderRequest& r;
  const RayCastInputs& in;
  const FrameSetup& f;
  const VolumeSampler<T>& sampler;
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    const GridCell& cell = s.cell;
    glm::vec3 rgb = s.rgb;
    if (f.phong) {
      const glm::vec3 reaching = in.lightVolume ? in.lightVolume->at(q + f.lightLookupOffset) : glm::vec3(1.f);
      if (in.normals) {
        const std::uint16_t* codes = in.normals->codes.data() + cell.base;
        rgb = in.shading->shade(rgb, cell, [codes](std::size_t offset) { return codes[offset]; }, reaching);
      } else { // no normal volume (memory): the same codes, computed per corner
        rgb = in.shading->shade(rgb, cell, [&](std::size_t offset) { return voxelNormalCode(sampler, f.space.indexGradientToWorld, cell.base + offset); },
                                reaching);
      }
    } else if (in.shVolume || in.aoHistograms) {
      // Read the coarse grid one grid spacing outside the surface: a grid point inside the
      // material sees no light, and would darken the surface between grid points.
      const glm::vec3 g = in.gradients ? in.gradients->trilinearAt(cell) : opacityGradient(sampler, *in.table, q, r.rayCast.interpolation);
      const glm::vec3 world = f.space.indexGradientToWorld * g;
      const float norm = glm::length(world);
      const glm::vec3 lookup = norm > 1e-6f ? q - f.gridLookupDistance * glm::vec3(f.space.vector(glm::dvec3(world / norm))) : q;
      if (in.shVolume) rgb *= f.shLightColor * std::max(0.f, in.shVolume->dot(lookup, f.shLight.data()));
      else rgb *= in.aoHistograms->visibility(lookup, *in.aoTable);
    }
    return rgb;
  }
};

/// A kind's shading policy and how its classification filters.
template <typename T, SampleKind Kind>
struct ShadingFor {
  using Type = ModelShading<T>;
  static constexpr Filtering filtering = Filtering::AsRequested;
  static Type make(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const VolumeSampler<T>& s) { return {r, in, f, s}; }
};
template <typename T>
struct ShadingFor<T, SampleKind::Unshaded> {
  using Type = Unshaded;
  static constexpr Filtering filtering = Filtering::Trilinear;
  static Type make(const RenderRequest&, const RayCastInputs&, const FrameSetup&, const VolumeSampler<T>&) { return {}; }
};
template <typename T>
struct ShadingFor<T, SampleKind::PhongCachedNormals> {
  using Type = NormalTableShading;
  static constexpr Filtering filtering = Filtering::Trilinear;
  static Type make(const RenderRequest&, const RayCastInputs& in, const FrameSetup&, const VolumeSampler<T>&) {
    return {in.shading, in.normals->codes.data()};
  }
};

template <typename T, SampleKind Kind>
PixelOutput castOne(const RenderRequest& r, const RayCastInputs& in, const FrameSetup& f, const VolumeSampler<T>& volumeSampler,
                    const BrickLookup& bricks, const glm::dvec3& qOrigin, const RaySetup& setup) {
  PixelOutput out;
  if (setup.span.empty()) return out;
  using Shading = ShadingFor<T, Kind>;
  TfClassification<T, Shading::filtering> classify(volumeSampler, *f.stepTable, *in.table, in.cells, r.rayCast.interpolation);
  typename Shading::Type shade = Shading::make(r, in, f, volumeSampler);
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
  const bool trilinear = r.rayCast.interpolation == Interpolation::Trilinear, plain = !in.lightVolume && !in.shVolume && !in.aoHistograms;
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
