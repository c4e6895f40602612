#include "Comparison/TumorViewRenderer.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/IndexSpace.h"
#include "Comparison/TumorMarchPolicies.h"
#include "Rendering/RayBox.h"
#include "Rendering/RayMarch.h"
#include "Rendering/RayMarchPolicies.h"
#include "Rendering/ScreenSpace/ScreenSpacePasses.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/Shading/NormalShading.h"
#include "Rendering/TileOrder.h"
#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace tv {

namespace {

void checkSameGrid(const Geometry& a, const Geometry& b) {
  if (a.size != b.size) throw InputError("tumor views", "the tumor index is not on the context volume's grid");
}

/// One pixel's ray in the volume's index space, for the per-pixel kernels below.
struct PixelRay {
  Ray ray;
  glm::dvec3 qo, qd; ///< index-space origin and direction (t stays mm)
  RaySpan volume;    ///< inside the volume's box
  std::size_t n;     ///< pixel index
};

/// Calls `kernel(PixelRay)` for every pixel whose ray meets the volume, tiles in parallel and
/// a tile's pixels in Z order (Rendering/TileOrder.h: neighbouring rays in turn, for the
/// caches; rows in parallel left 548 rays between vertical neighbours); throws Cancelled
/// (after the tiles in flight) when asked.
template <typename Kernel>
void forEachPixelRay(const Camera& camera, int width, int height, const IndexSpace& space, ProgressReporter& progress,
                     const Kernel& kernel) {
  const Camera::PixelRays rays = camera.pixelRays(width, height);
  tbb::parallel_for(0, tileCount(width, height), [&](int tile) {
    if (progress.cancelRequested()) return;
    forEachTilePixel(tileRect(tile, width, height), [&](int x, int y) {
      PixelRay p;
      p.ray = rays(x, y);
      p.qo = space.point(p.ray.origin);
      p.qd = space.vector(p.ray.direction);
      p.volume = intersectBox(p.qo, p.qd, glm::dvec3(0.0), space.boxHi);
      p.n = std::size_t(y) * std::size_t(width) + std::size_t(x);
      // A non-finite exit comes only from a non-finite camera: its march would never end.
      if (!p.volume.empty() && std::isfinite(p.volume.exit)) kernel(p);
    });
  });
  if (progress.cancelRequested()) throw Cancelled();
}

} // namespace

RenderResult renderContextView(const ContextViewRequest& r, EffectGraph& graph, ProgressReporter& progress) {
  if (!r.context || !r.index) throw InputError("tumor context view", "no context volume or tumor index");
  checkSameGrid(r.context->geometry, r.index->geometry);
  RenderRequest context;
  context.volume = r.context;
  context.transferFunction = r.contextTf;
  context.camera = r.camera;
  context.phong = r.phong;
  RenderResult result;
  const TransferFunctionTable& table = graph.table(context, result.built);
  // Shaded as the Blinn-Phong model shades: each voxel's normal code from the cached normal
  // volume, the frame's table of shaded codes, a sample blending its corners' shades. Without
  // the memory for the normal volume: per-sample Blinn-Phong on the opacity gradient.
  const NormalVolume* normals = graph.useCachedNormals(context) ? &graph.normals(context, result.built) : nullptr;
  const GradientVolume* gradients = !normals && graph.useCachedGradients(context) ? &graph.gradients(context, result.built) : nullptr;
  const BrickLookup bricks(&graph.bricks(context, result.built), &graph.brickClasses(context, result.built));
  const CellOccupancy& cells = graph.cellOccupancy(context, result.built);
  result.allocate(r.width, r.height);
  const IndexSpace space = IndexSpace::of(r.context->geometry);
  const VolumeSampler<float> sampler(*r.context);
  const CodeSampler codes{*r.index, 3 * r.timePoint};
  const std::vector<ShadingLight> lights = worldLights({RenderLight{}}, r.camera);
  const ShadingTable shadingTable = normals ? ShadingTable::build(lights, glm::vec3(-r.camera.forward()), r.phong) : ShadingTable{};
  const glm::dvec3 boxLo = glm::dvec3(r.box.lo[0], r.box.lo[1], r.box.lo[2]) - 0.5,
                   boxHi = glm::dvec3(r.box.hi[0], r.box.hi[1], r.box.hi[2]) + 0.5;
  const double step = r.stepMm;
  TransferFunctionTable stepTable = table; // opacity corrected for one whole step
  for (glm::vec4& e : stepTable.entries) e.a = correctedOpacity(e.a, float(step));
  // Clipping narrows each ray's span through the context: the box in index space, the plane
  // in world space (the ray's t is the same in both).
  const bool clipped = r.clip.active();
  const glm::dvec3 clipLo = glm::clamp(r.clip.boxLo, 0.0, 1.0) * space.boxHi, clipHi = glm::clamp(r.clip.boxHi, 0.0, 1.0) * space.boxHi;
  auto clipContext = [&](const Ray& ray, const glm::dvec3& qo, const glm::dvec3& qd, double& from, double& to) {
    const RaySpan box = intersectBox(qo, qd, clipLo, clipHi);
    if (box.empty()) return false;
    from = std::max(from, box.enter);
    to = std::min(to, box.exit);
    if (r.clip.plane) {
      const double facing = glm::dot(ray.direction, r.clip.planeNormal);
      const double side = glm::dot(ray.origin - r.clip.planePoint, r.clip.planeNormal); // > 0: removed side
      if (facing == 0.0) {
        if (side > 0) return false;
      } else {
        const double t = -side / facing;
        if (facing > 0) to = std::min(to, t); // heading into the removed side
        else from = std::max(from, t);
      }
    }
    return from < to;
  };
  const TransparentStart transparent({&table, &stepTable}); // once per frame: it scans the tables
  forEachPixelRay(r.camera, r.width, r.height, space, progress, [&](const PixelRay& p) {
    const Ray& ray = p.ray;
    const std::size_t n = p.n;
    const glm::vec3 toEye(-ray.direction);
    MarchRay m;
    m.origin = p.qo;
    m.direction = p.qd;
    m.inverse = reciprocal(p.qd);
    m.step = step;
    m.enter = p.volume.enter;
    m.exit = p.volume.exit;
    const RaySpan box = r.box.empty() ? RaySpan{} : intersectBox(p.qo, p.qd, m.inverse, boxLo, boxHi);
    if (!box.empty()) {
      // Inside the box only tumor, opaque: the first voxel with a code ends the ray.
      MarchRay inBox = m;
      inBox.enter = box.enter;
      inBox.exit = box.exit;
      OpaqueTumor tumor{codes};
      TumorHeadlight light{codes, space.indexGradientToWorld, toEye};
      FrontToBack surface(ray, 0.5f, 1.f);
      if (marchRay(inBox, noBricks(), tumor, light, surface)) {
        result.color[n] = surface.color;
        result.depth[n] = surface.depth;
        result.firstHit[n] = surface.hit;
        return;
      }
      m.enter = box.exit; // the context in front of the box is skipped
    }
    if (clipped && !clipContext(ray, p.qo, p.qd, m.enter, m.exit)) return;
    TfClassification<float, Filtering::Trilinear> classify(sampler, stepTable, table, &cells, Interpolation::Trilinear, transparent);
    FrontToBack composite(ray, float(r.surfaceOpacity), float(r.earlyTerminationOpacity));
    if (normals) {
      NormalTableShading shade{&shadingTable, normals->codes.data()};
      marchRay(m, bricks, classify, shade, composite);
    } else {
      GradientBlinnPhong<float> shade{sampler, table, gradients, space.indexGradientToWorld, toEye, lights, r.phong};
      marchRay(m, bricks, classify, shade, composite);
    }
    result.color[n] = composite.color;
    result.depth[n] = composite.depth;
    result.firstHit[n] = composite.hit;
  });
  result.model = "tumor-context-view";
  return result;
}

CloseupResult renderCloseup(const CloseupRequest& r, ProgressReporter& progress) {
  if (!r.index) throw InputError("tumor intersection closeup", "no tumor index");
  CloseupResult out;
  RenderResult& result = out.image;
  result.allocate(r.width, r.height);
  out.outerDepth.assign(result.color.size(), RenderResult::noDepth());
  const IndexSpace space = IndexSpace::of(r.index->geometry);
  const CodeSampler codes{*r.index, 3 * r.timePoint};
  const float outside = correctedOpacity(float(r.outsideOpacityPerMm), float(r.stepMm));
  const double radius2 = r.lensRadiusMm * r.lensRadiusMm;
  int shownMasks = 0; // mask mode: a mask is shown while its single region is selected
  for (int m : {1, 2, 4}) shownMasks |= r.selected[std::size_t(m)] ? m : 0;
  const glm::dvec3 boxLo = glm::dvec3(r.box.lo[0], r.box.lo[1], r.box.lo[2]) - 1.0,
                   boxHi = glm::dvec3(r.box.hi[0], r.box.hi[1], r.box.hi[2]) + 1.0;
  std::optional<VolumeSampler<float>> plane;
  if (r.axialPlaneMm && r.context && r.context->geometry.size == r.index->geometry.size) plane.emplace(*r.context);
  const double window = std::max(1e-12, r.windowHi - r.windowLo);
  forEachPixelRay(r.camera, r.width, r.height, space, progress, [&](const PixelRay& p) {
    const Ray& ray = p.ray;
    const glm::dvec3 &qo = p.qo, &qd = p.qd;
    const std::size_t n = p.n;
    // Nothing but tumor is drawn: march only through the box around it. Samples stay on the
    // grid of steps from the volume's entry, so the box changes no sample.
    RaySpan volume = p.volume;
    if (!r.box.empty()) {
      const RaySpan box = intersectBox(qo, qd, boxLo, boxHi);
      if (box.empty() && !plane) return;
      const double skipped = std::floor(std::max(0.0, box.enter - volume.enter) / r.stepMm);
      volume.enter += skipped * r.stepMm;
      volume.exit = std::min(volume.exit, box.exit);
    }
    const glm::vec3 toEye(-ray.direction);
    MarchRay m;
    m.origin = qo;
    m.direction = qd;
    m.inverse = reciprocal(qd);
    m.enter = volume.enter;
    m.exit = volume.exit;
    m.step = r.stepMm;
    CloseupRegions regions{codes, ray, r.selected, r.overlapMode, shownMasks, r.lensCentre, radius2};
    CloseupShading light{{codes, space.indexGradientToWorld, toEye}};
    CloseupCompositing composite{r.opacity, r.overlapMode, outside, float(r.earlyTerminationOpacity)};
    marchRay(m, noBricks(), regions, light, composite);
    glm::vec4& outer = composite.color; // what the ray gathers from transparent tumor
    result.depth[n] = composite.depth;
    result.firstHit[n] = composite.hit;
    out.outerDepth[n] = composite.outerDepth;
    if (plane && ray.direction.z != 0.0) {
      // The patient axial plane (world S = const), inside the lens, in front of whatever the
      // ray ended on; the ray's t is the same in world and index space.
      const double t = (*r.axialPlaneMm - ray.origin.z) / ray.direction.z;
      const glm::dvec3 world = ray.origin + ray.direction * t;
      const bool inFront = !std::isfinite(result.depth[n]) || t < double(result.depth[n]);
      if (t > p.volume.enter && t < p.volume.exit && inFront && glm::dot(world - r.lensCentre, world - r.lensCentre) <= radius2) {
        const float grey = float(std::clamp((double(plane->trilinear(glm::vec3(qo + qd * t))) - r.windowLo) / window, 0.0, 1.0));
        const float a = float(r.planeOpacity);
        outer = glm::vec4(glm::vec3(grey * a) + (1.f - a) * glm::vec3(outer), a + (1.f - a) * outer.a);
      }
    }
    result.color[n] = outer;
  });
  ScreenSpaceSettings s;
  s.ssao = r.ssao;
  s.ssaoColorBleeding = true;
  if (r.ssao) applySsao(result, s);
  applyContours(result, s);
  // Contour hints of the occluders: light grey where the outer-hit depth jumps.
  RenderResult hints;
  hints.allocate(r.width, r.height);
  hints.depth = out.outerDepth;
  for (std::size_t i = 0; i < hints.color.size(); ++i) hints.color[i] = glm::vec4(0.f, 0.f, 0.f, 0.f);
  applyContours(hints, s);
  for (std::size_t i = 0; i < hints.color.size(); ++i)
    if (hints.color[i].a > 0.f) result.color[i] = glm::vec4(glm::mix(glm::vec3(result.color[i]), glm::vec3(0.75f), 0.6f), std::max(result.color[i].a, 0.6f));
  result.model = "tumor-intersection-closeup";
  return out;
}

glm::dvec3 projectedSphere(const Camera& camera, int width, int height, const glm::dvec3& centre, double radiusMm) {
  const Camera::PixelRays rays = camera.pixelRays(width, height);
  const glm::dvec3 d = centre - rays.eye;
  const double z = glm::dot(d, rays.forward), distance = glm::length(d);
  if (z <= 0 || distance <= radiusMm) return glm::dvec3(0.0);
  const double u = glm::dot(d, rays.right) / z / (rays.tanHalf * rays.aspect), v = glm::dot(d, rays.up) / z / rays.tanHalf;
  const double angular = std::asin(radiusMm / distance); // half-angle the sphere subtends
  const double pixels = std::tan(angular) / rays.tanHalf * 0.5 * height;
  return glm::dvec3((u + 1) * 0.5 * width - 0.5, (1 - v) * 0.5 * height - 0.5, pixels);
}

void drawLensRing(RenderResult& image, const Camera& camera, const glm::dvec3& centre, double radiusMm) {
  const glm::dvec3 ring = projectedSphere(camera, image.width, image.height, centre, radiusMm);
  if (!(ring.z > 0)) return;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (std::abs(std::hypot(x - ring.x, y - ring.y) - ring.z) <= 1.0) image.color[image.index(x, y)] = glm::vec4(1.f, 0.f, 0.f, 1.f);
}

} // namespace tv
