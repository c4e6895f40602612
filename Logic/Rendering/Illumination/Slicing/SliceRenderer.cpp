#include "Rendering/Illumination/Slicing/SliceRenderer.h"

#include "Rendering/Illumination/Slicing/LightBuffer.h"
#include "Rendering/Illumination/Slicing/OpticalDepthTable.h"

#include "Rendering/Compositing.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
#include "Rendering/RayCaster.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace tv {

void perpendicularBasis(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
  // The axis least aligned with n keeps the cross product well conditioned.
  const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : (std::abs(n.y) < 0.6 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  u = glm::normalize(glm::cross(n, a));
  v = glm::cross(n, u);
}

std::vector<glm::dvec2> diskPattern(int count) {
  std::vector<glm::dvec2> points;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < std::max(1, count); ++i) {
    const double radius = i == 0 ? 0.0 : std::sqrt((double(i) + 0.5) / double(count));
    points.emplace_back(radius * std::cos(i * golden), radius * std::sin(i * golden));
  }
  return points;
}

namespace {

using slicing::BlurKernel;
using slicing::LightBuffer;
using slicing::TexelRect;

/// One pixel's ray, in the slice parameterisation: the sample on slice s is at index-space
/// q = start + s * perSlice; `first..last` are the slices inside the box (last < first: none).
constexpr float kDark = 1e-3f;
constexpr int kBatch = 8; ///< slices per view pass (see the slice loop)

/// The first whole number at or after a leap's `leave` parameter, in current + 1 .. limit
/// (any leave, NaN included, moves at least one on and never past the limit).
TV_INLINE int leapTo(double leave, int current, int limit) {
  if (!(leave > double(current) + 1.0)) return std::min(current + 1, limit);
  if (!(leave < double(limit))) return limit;
  return int(std::ceil(leave));
}

/// How a row pass is compiled: for the baseline, for AVX2 (VEX and SSE4.1's rounding: the
/// baseline's bits) or for AVX2 and FMA (fused multiply-adds: shorter per-sample chains, other
/// last bits than the baseline's; as the ray caster's tiles, Rendering/RayCaster.h).
enum class RowCode { Baseline, Avx2, Avx2Fma };

#if defined(__x86_64__) && defined(__GNUC__)
template <typename Row>
__attribute__((target("avx2"))) void rowAvx2(const Row& row, int i) {
  row(i);
}
template <typename Row>
__attribute__((target("avx2,fma"))) void rowAvx2Fma(const Row& row, int i) {
  row(i);
}
#endif

/// `row(i)` for i in [lo, hi), in parallel, compiled as `code` says. `row` must be a
/// TV_INLINE_LAMBDA, so that its body is compiled inside the chosen copy.
template <typename Row>
void parallelRows(int lo, int hi, RowCode code, const Row& row) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (code == RowCode::Avx2Fma) return tbb::parallel_for(lo, hi, [&](int i) { rowAvx2Fma(row, i); });
  if (code == RowCode::Avx2) return tbb::parallel_for(lo, hi, [&](int i) { rowAvx2(row, i); });
#endif
  (void)code;
  tbb::parallel_for(lo, hi, [&](int i) { row(i); });
}

struct PixelSlices {
  glm::vec3 start, perSlice, toEye;
  float tStart, tPerSlice; ///< mm along the ray of slice 0 and per slice
  float segmentMm;         ///< ray length between two slices
  int first = 0, last = -1;
};

template <typename T>
void sliceAll(const Image<T>& volume, const RenderRequest& r, const RayCastInputs& in, const SlicingPlan& plan,
              RenderResult& result, ProgressReporter& progress) {
  const Geometry& g = volume.geometry;
  const IndexSpace space = IndexSpace::of(g);
  const glm::dvec3 n = plan.sliceNormal, l = plan.toLight;
  const double lightDotNormal = glm::dot(l, n);
  glm::dvec3 U, V;
  perpendicularBasis(l, U, V);

  // Extent of the box along the slice normal and on the light-buffer plane.
  double dLo = INFINITY, dHi = -INFINITY, uLo = INFINITY, uHi = -INFINITY, vLo = INFINITY, vHi = -INFINITY;
  for (const glm::dvec3& corner : g.cornerCentres()) {
    dLo = std::min(dLo, glm::dot(corner, n)), dHi = std::max(dHi, glm::dot(corner, n));
    uLo = std::min(uLo, glm::dot(corner, U)), uHi = std::max(uHi, glm::dot(corner, U));
    vLo = std::min(vLo, glm::dot(corner, V)), vHi = std::max(vHi, glm::dot(corner, V));
  }
  const int slices = std::max(1, plan.slices);
  const double spacing = std::max((dHi - dLo) / slices, 1e-9);
  auto sliceD = [&](int s) { return dHi - (double(s) + 0.5) * spacing; };

  // The light buffer: texel (a, b) is the light ray through u = uLo + a tau, v = vLo + b tau.
  const int size = std::clamp(plan.bufferSize, 2, 8192);
  const double tau = std::max({uHi - uLo, vHi - vLo, 1e-6}) / double(size - 1);
  uLo -= tau, vLo -= tau; // one texel of margin: light enters the box unattenuated
  const int bufferU = int(std::ceil((uHi - uLo) / tau)) + 2, bufferV = int(std::ceil((vHi - vLo) / tau)) + 2;
  const double lightPathMm = spacing / lightDotNormal; // light travel between two slices
  const glm::dvec3 qLight = space.vector(l);
  TransferFunctionTable lightTable = *in.table; // opacity of one light step between slices
  for (glm::vec4& e : lightTable.entries) e.a = correctedOpacity(e.a, float(lightPathMm));
  // Index-space point of texel (a, b) on slice s: texelBase + (a, b) steps + lambda l.
  const glm::dvec3 texelBase = space.point(uLo * U + vLo * V), texelA = space.vector(tau * U), texelB = space.vector(tau * V);
  const double normalA = tau * glm::dot(U, n) / lightDotNormal, normalB = tau * glm::dot(V, n) / lightDotNormal,
               normalBase = glm::dot(uLo * U + vLo * V, n) / lightDotNormal;
  // Buffer coordinates of an index-space point: (a, b) = A q + offset.
  const glm::dmat3 indexToWorld = g.direction * glm::dmat3(glm::dvec3(g.spacing[0], 0, 0), glm::dvec3(0, g.spacing[1], 0),
                                                           glm::dvec3(0, 0, g.spacing[2]));
  const glm::vec3 aFromIndex = glm::vec3(glm::transpose(indexToWorld) * U / tau), bFromIndex = glm::vec3(glm::transpose(indexToWorld) * V / tau);
  const float aOffset = float((glm::dot(g.origin, U) - uLo) / tau), bOffset = float((glm::dot(g.origin, V) - vLo) / tau);
  const double blurRadius =
      std::tan(glm::radians(std::clamp(plan.coneAngleDeg, 0.0, 80.0))) * std::sqrt(lightPathMm * std::max(0.0, plan.coneLengthMm)) / tau;
  const BlurKernel blur = plan.coneSamples > 1 && blurRadius > 1e-3 ? BlurKernel::of(diskPattern(plan.coneSamples), blurRadius)
                                                                    : BlurKernel{};
  LightBuffer arriving, transmitted; // padded by the blur's reach: the blur reads 1 there
  arriving.allocate(bufferU, bufferV, blur.reach);
  if (!blur.empty()) transmitted.allocate(bufferU, bufferV, blur.reach);

  // Pixels.
  result.allocate(r.width, r.height);
  const std::size_t pixelCount = result.color.size();
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const bool frontToBack = glm::dot(r.camera.forward(), n) < 0.0;
  std::vector<PixelSlices> pixels(pixelCount);
  const glm::dvec3 qEye = space.point(rays.eye);
  const double eyeD = glm::dot(rays.eye, n);
  // The setup before the first slice takes a large frame's first half second (1536^2: 0.67
  // of 1.2 s, measured from Python's Ctrl-C): its loops poll per image row.
  CancelLatch cancel(progress);
  // The light and view passes run compiled for AVX2 + FMA where the CPU has them. The two
  // per-pixel setup passes (a seventh of a multidirectional-occlusion frame in perf) run
  // compiled for AVX2 without FMA: the baseline's bits, but their ceil and floor become one
  // rounding instruction each instead of calls into libm (2 % of a frame).
  const bool avx2 = avx2FmaKernels();
  const RowCode samplePasses = avx2 ? RowCode::Avx2Fma : RowCode::Baseline, setupPasses = avx2 ? RowCode::Avx2 : RowCode::Baseline;
  parallelRows(0, r.height, setupPasses, [&](int y) TV_INLINE_LAMBDA {
    if (cancel.stop()) return;
    for (int x = 0; x < r.width; ++x) {
      const Ray ray = rays(x, y);
      PixelSlices& p = pixels[result.index(x, y)];
      const double dirN = glm::dot(ray.direction, n);
      if (std::abs(dirN) < 1e-9) continue; // parallel to the slices: crosses none
      const glm::dvec3 qDirection = space.vector(ray.direction);
      const RaySpan span = intersectBox(qEye, qDirection, glm::dvec3(0.0), space.boxHi);
      if (span.empty()) continue;
      // t(s) = (d(s) - eye . n) / (dir . n); s(t) inverts it.
      const double tStart = (sliceD(0) - eyeD) / dirN, tPerSlice = -spacing / dirN;
      const double s0 = (span.enter - tStart) / tPerSlice, s1 = (span.exit - tStart) / tPerSlice;
      p.first = std::max(0, int(std::ceil(std::min(s0, s1))));
      p.last = std::min(slices - 1, int(std::floor(std::max(s0, s1))));
      p.tStart = float(tStart);
      p.tPerSlice = float(tPerSlice);
      p.start = glm::vec3(qEye + qDirection * tStart);
      p.perSlice = glm::vec3(qDirection * tPerSlice);
      p.toEye = glm::vec3(-ray.direction);
      p.segmentMm = float(std::abs(tPerSlice));
    }
  });
  cancel.throwIfStopped();
  result.workingBytes = pixels.size() * sizeof(PixelSlices) + (arriving.data.size() + transmitted.data.size()) * sizeof(float);

  const VolumeSampler<T> sampler(volume);
  const BrickLookup bricks(in.bricks, in.brickClasses);
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  const glm::vec3 boxHi(space.boxHi);
  auto inside = [&](const glm::vec3& q) {
    return q.x >= 0.f && q.y >= 0.f && q.z >= 0.f && q.x <= boxHi.x && q.y <= boxHi.y && q.z <= boxHi.z;
  };
  // A sample in an empty brick, or in a cell whose 8 voxels all classify to zero opacity,
  // draws and attenuates nothing: neither is interpolated. The cell of a sample inside the
  // box (up to rounding: its fractions may leave [0, 1] by a rounding error) serves the
  // scalar and the cached gradients.
  const std::uint64_t* cellBits = in.cells ? in.cells->bits.data() : nullptr;
  auto visibleCell = [&](const glm::vec3& q, GridCell& cell) TV_INLINE_LAMBDA {
    if (bricks.empty(q)) return false;
    const auto index = sampler.cellIndexInside(q);
    if (cellBits && !CellOccupancy::visible(cellBits, index.base)) return false;
    cell = sampler.cellAt(index, q);
    return true;
  };
  const bool nearest = r.rayCast.interpolation == Interpolation::Nearest;
  auto valueAt = [&](const GridCell& cell) TV_INLINE_LAMBDA { return nearest ? sampler.nearestAt(cell) : sampler.trilinearAt(cell); };
  const float surface = float(r.rayCast.surfaceOpacity), termination = float(r.rayCast.earlyTerminationOpacity);
  std::vector<std::uint64_t> rowSamples(std::size_t(r.height), 0);
  const OpticalDepthTable opticalDepth(*in.table); // the view's segments differ per pixel
  const TransparentStart viewTransparent({in.table}), lightTransparent({in.table, &lightTable});

  // Slices only over the visible brick range: before it the light is unattenuated and no
  // pixel samples anything, after it nothing more is drawn.
  int sFirst = 0, sLast = slices - 1;
  if (bricks.classData) {
    const glm::dvec3 dPerIndex = glm::transpose(indexToWorld) * n;
    const double dOrigin = glm::dot(g.origin, n);
    double visLo = INFINITY, visHi = -INFINITY;
    for (int bk = 0; bk <= bricks.lastZ; ++bk)
      for (int bj = 0; bj <= bricks.lastY; ++bj)
        for (int bi = 0; bi <= bricks.lastX; ++bi) {
          if (bricks.emptyBrick({bi, bj, bk})) continue;
          const glm::dvec3 lo = glm::dvec3(bi, bj, bk) * double(bricks.size);
          const glm::dvec3 hi = glm::min(lo + double(bricks.size), space.boxHi);
          double dMin = dOrigin, dMax = dOrigin;
          for (int c = 0; c < 3; ++c) {
            dMin += std::min(dPerIndex[c] * lo[c], dPerIndex[c] * hi[c]);
            dMax += std::max(dPerIndex[c] * lo[c], dPerIndex[c] * hi[c]);
          }
          visLo = std::min(visLo, dMin), visHi = std::max(visHi, dMax);
        }
    if (visLo > visHi) sLast = -1; // nothing visible
    else {
      // sliceD(s) = dHi - (s + 0.5) spacing, decreasing in s; one slice of margin each side.
      sFirst = std::max(0, int(std::floor((dHi - visHi) / spacing - 0.5)) - 1);
      sLast = std::min(slices - 1, int(std::ceil((dHi - visLo) / spacing - 0.5)) + 1);
    }
  }

  // Per image row, its pixels ordered by their first slice, and those being composited: each
  // slice visits only the pixels it crosses that still take light.
  struct RowState {
    std::vector<int> order, active;
    std::size_t next = 0;
    int remaining = 0;
  };
  std::vector<RowState> rowStates(std::size_t(r.height));
  parallelRows(0, r.height, setupPasses, [&](int y) TV_INLINE_LAMBDA {
    if (cancel.stop()) return;
    RowState& row = rowStates[std::size_t(y)];
    for (int x = 0; x < r.width; ++x) {
      PixelSlices& p = pixels[result.index(x, y)];
      if (bricks.classData && p.first <= p.last) {
        // The pixel's slices from its first to its last sample in a brick that may be visible
        // (leaping over empty bricks from both ends): the samples outside draw nothing.
        const glm::dvec3 perSlice(p.perSlice);
        const glm::dvec3 inverse = reciprocal(perSlice);
        const BrickRay forward(bricks, glm::dvec3(p.start), inverse);
        while (p.first <= p.last) {
          const glm::vec3 q = p.start + p.perSlice * float(p.first);
          if (!bricks.empty(q)) break;
          p.first = leapTo(forward.region(q).leave, p.first, p.last + 1);
        }
        const int last = p.last; // backward, the ray parameter is last - s
        const BrickRay backward(bricks, glm::dvec3(p.start) + perSlice * double(last), -inverse); // 1 / -x is -(1 / x) exactly
        while (p.first <= p.last) {
          const glm::vec3 q = p.start + p.perSlice * float(p.last);
          if (!bricks.empty(q)) break;
          p.last = last - leapTo(backward.region(q).leave, last - p.last, last - p.first + 1);
        }
      }
      if (p.first <= p.last && p.first <= sLast) row.order.push_back(x);
    }
    std::stable_sort(row.order.begin(), row.order.end(),
                     [&](int a, int b) { return pixels[result.index(a, y)].first < pixels[result.index(b, y)].first; });
    row.remaining = int(row.order.size());
  });
  cancel.throwIfStopped();
  int remaining = 0;
  for (const RowState& row : rowStates) remaining += row.remaining;

  // With a cone blur: outside `dirty` every texel of `arriving` (and of `transmitted`, `lit`)
  // is exactly 1. Without one, `rowDirty` says the same per row and `dirty` stays empty.
  TexelRect dirty;
  std::vector<TexelRect> attenuatedRows(std::size_t(arriving.nv));
  std::vector<TexelRect> rowDirty(std::size_t(arriving.nv));
  // The light pass of slice s: attenuate each texel's light by the slice (in place), a row
  // at a time, then gather the cone for the next slice; `dirty` grows by what it touched.
  const glm::dvec3 rowStep = texelA - qLight * normalA, rowInverse = reciprocal(rowStep); // the same for every row and slice
  auto lightRow = [&](int s, int b, LightBuffer& buffer) TV_INLINE_LAMBDA {
    const double lambda0 = sliceD(s) / lightDotNormal - normalBase;
    // Along a row the texel's point moves on a line: only the part inside the box attenuates.
    const glm::dvec3 rowStart = texelBase + texelB * double(b) + qLight * (lambda0 - normalB * b);
    const RaySpan inBox = intersectBox(rowStart, rowStep, rowInverse, glm::dvec3(0.0), space.boxHi);
    TexelRect& attenuated = attenuatedRows[std::size_t(b)];
    attenuated = TexelRect{};
    if (inBox.empty()) return;
    const int aLo = std::max(0, int(std::ceil(inBox.enter))), aHi = std::min(buffer.nu - 1, int(std::floor(inBox.exit)));
    float* light = buffer.row(b);
    const BrickRay leaper(bricks, rowStart, rowInverse);
    for (int a = aLo; a <= aHi; ++a) {
      if (light[a] == 0.f) continue; // dark: nothing to attenuate
      const glm::vec3 q(rowStart + rowStep * double(a));
      if (!inside(q)) continue;
      if (bricks.empty(q)) { // leap to the texel after the empty bricks around q
        a = leapTo(leaper.region(q).leave, a, aHi + 1) - 1;
        continue;
      }
      const auto index = sampler.cellIndexInside(q); // q is inside: the same cell as trilinear(q)
      if (cellBits && !CellOccupancy::visible(cellBits, index.base)) continue; // air
      const float value = sampler.trilinearAt(sampler.cellAt(index, q));
      if (lightTransparent(value)) continue; // zero opacity without a lookup
      const float alpha = lightTable.lookup(value).a;
      if (!(alpha > 0.f)) continue;
      light[a] *= 1.f - alpha;
      // Light below kDark is taken as none (an error below kDark in the light; the samples
      // behind the lit surface are not worth taking).
      if (light[a] < kDark) light[a] = 0.f;
      attenuated.add(a, a, b);
    }
  };
  // With a cone blur, one pass over the rows per slice s: the blur of slice s - 1's light
  // (`pending`: it reads the whole of `arriving`, written by the pass before, and writes
  // `transmitted`), the copy of the light arriving at s, then s's attenuation of that row, in
  // place. Each texel goes through the same operations as with a pass for the light and one
  // for the blur, and the threads join once a slice instead of twice (see the batch below).
  bool pending = false;
  auto blurAndLight = [&](int s, LightBuffer& kept) {
    const TexelRect rect = dirty; // grown by the blur's reach when `pending`
    LightBuffer& target = pending ? transmitted : arriving;
    parallelRows(0, arriving.nv, samplePasses, [&](int b) TV_INLINE_LAMBDA {
      const bool inRect = !rect.empty() && b >= rect.bLo && b <= rect.bHi;
      if (pending && inRect) {
#if defined(__x86_64__) && defined(__GNUC__)
        if (avx2) blur.applyRowAvx2(arriving, transmitted, b, rect.aLo, rect.aHi);
        else
#endif
          blur.applyRow(arriving, transmitted, b, rect.aLo, rect.aHi);
      }
      if (inRect) kept.copyRow(target, b, rect.aLo, rect.aHi);
      if (s < sLast) lightRow(s, b, target);
    });
    if (pending) std::swap(arriving, transmitted);
    pending = false;
    if (s == sLast) return;
    for (const TexelRect& attenuated : attenuatedRows) dirty.add(attenuated);
    if (!dirty.empty()) {
      dirty = dirty.grown(blur.reach, arriving.nu, arriving.nv);
      pending = true;
    }
  };

  // The slices go in batches: the light pass runs over the batch's slices first, keeping the
  // light arriving at each, then one view pass composites every pixel over all of them. Each
  // pixel's samples and the light they read are those of one slice at a time, in the same
  // order: the image is the same as one view pass per slice. (Profile: with one view pass per
  // slice, every slice streamed the whole image's pixel state - 7 MB at 384 x 384 - through
  // the cache, and paid one more join of the threads.)
  std::vector<LightBuffer> lit(std::size_t(std::clamp(sLast - sFirst + 1, 0, kBatch))); // the light arriving at each slice of a batch
  for (LightBuffer& buffer : lit) buffer.allocate(bufferU, bufferV, 0);
  result.workingBytes += lit.size() * (lit.empty() ? 0 : lit[0].data.size()) * sizeof(float);
  for (int s0 = sFirst; s0 <= sLast && remaining > 0; s0 += kBatch) {
    const int s1 = std::min(sLast, s0 + kBatch - 1);
    if (blur.empty()) {
      // Without a cone blur a texel's light depends only on the same texel at the slice
      // before: a task takes its row through every slice of the batch, one join of the
      // threads a batch instead of one a slice (a light pass is ~14 k texels at 384^2, about
      // the cost of a few joins: perf had libtbb and the kernel at 7.6 % of the frame benchmark's
      // samples, about half of which are frames).
      // Each row keeps its own dirty columns; outside them its light is exactly 1.
      if (progress.cancelRequested()) throw Cancelled();
      parallelRows(0, arriving.nv, samplePasses, [&](int b) TV_INLINE_LAMBDA {
        TexelRect& own = rowDirty[std::size_t(b)];
        for (int s = s0; s <= s1; ++s) {
          if (!own.empty()) lit[std::size_t(s - s0)].copyRow(arriving, b, own.aLo, own.aHi);
          if (s == sLast) break;
          lightRow(s, b, arriving);
          own.add(attenuatedRows[std::size_t(b)]);
        }
      });
    } else {
      for (int s = s0; s <= s1; ++s) {
        if (progress.cancelRequested()) throw Cancelled();
        blurAndLight(s, lit[std::size_t(s - s0)]);
      }
    }
    // View: each pixel's samples on the batch's slices, each lit by the light arriving at its slice.
    auto viewRow = [&](int y) TV_INLINE_LAMBDA {
      RowState& row = rowStates[std::size_t(y)];
      while (row.next < row.order.size() && pixels[result.index(row.order[row.next], y)].first <= s1)
        row.active.push_back(row.order[row.next++]);
      if (row.active.empty()) return;
      std::uint64_t count = 0;
      std::size_t kept = 0;
      for (const int x : row.active) {
        const std::size_t i = result.index(x, y);
        PixelSlices& p = pixels[i];
        bool done = false;
        for (int s = std::max(s0, p.first); s <= s1 && !done; ++s) {
          done = s >= p.last;
          const glm::vec3 q = p.start + p.perSlice * float(s);
          GridCell cell;
          if (!visibleCell(q, cell)) continue;
          const float value = valueAt(cell);
          ++count;
          if (viewTransparent(value)) continue; // zero opacity without a lookup
          const glm::vec4 classified = opticalDepth.segment(value, p.segmentMm);
          const float alpha = classified.a;
          if (!(alpha > 0.f)) continue;
          const float light = lit[std::size_t(s - s0)].at(glm::dot(aFromIndex, q) + aOffset, glm::dot(bFromIndex, q) + bOffset);
          glm::vec3 rgb(classified);
          if (plan.phong) {
            const glm::vec3 gradient =
                in.gradients ? in.gradients->trilinearAt(cell) : opacityGradient(sampler, *in.table, q, r.rayCast.interpolation);
            rgb = shadeBlinnPhong(rgb, space.indexGradientToWorld * gradient, p.toEye, lights, r.phong, glm::vec3(light));
          } else {
            rgb *= light;
          }
          glm::vec4& c = result.color[i];
          if (frontToBack) {
            const float before = c.a;
            compositeFrontToBack(c, rgb, alpha);
            if (before < surface && c.a >= surface) {
              const float t = p.tStart + p.tPerSlice * float(s);
              result.depth[i] = t;
              result.firstHit[i] = glm::vec3(rays.eye + glm::dvec3(-p.toEye) * double(t));
            }
            if (c.a >= termination) done = true; // early ray termination
          } else {
            c = glm::vec4(rgb * alpha, alpha) + (1.f - alpha) * c; // "over", back to front
          }
        }
        if (done) --row.remaining;
        else row.active[kept++] = x;
      }
      row.active.resize(kept);
      rowSamples[std::size_t(y)] += count;
    };
    parallelRows(0, r.height, samplePasses, viewRow);
    remaining = 0;
    for (const RowState& row : rowStates) remaining += row.remaining;
  }

  if (!frontToBack) {
    // Composited back to front, the surface depth is found afterwards: opacity alone, front
    // to back over the same slice samples, stopping at the surface.
    tbb::parallel_for(0, r.height, [&](int y) {
      for (int x = 0; x < r.width; ++x) {
        const std::size_t i = result.index(x, y);
        const PixelSlices& p = pixels[i];
        float accumulated = 0.f;
        for (int s = p.last; s >= p.first; --s) {
          const glm::vec3 q = p.start + p.perSlice * float(s);
          GridCell cell;
          if (!visibleCell(q, cell)) continue;
          const float alpha = opticalDepth.segment(valueAt(cell), p.segmentMm).a;
          accumulated += (1.f - accumulated) * alpha;
          if (accumulated >= surface) {
            const float t = p.tStart + p.tPerSlice * float(s);
            result.depth[i] = t;
            result.firstHit[i] = glm::vec3(rays.eye + glm::dvec3(-p.toEye) * double(t));
            break;
          }
        }
      }
    });
  }
  result.samples = 0;
  for (std::uint64_t c : rowSamples) result.samples += c;
}

} // namespace

SlicingPlan occlusionPlan(const OcclusionSettings& s, const glm::dvec3& sliceNormal, const glm::dvec3& toLight) {
  SlicingPlan plan;
  plan.sliceNormal = sliceNormal;
  plan.toLight = toLight;
  plan.slices = s.slices;
  plan.bufferSize = s.bufferSize;
  plan.coneAngleDeg = s.coneAngleDeg;
  plan.coneLengthMm = s.coneLengthMm;
  plan.coneSamples = s.samples;
  plan.phong = false;
  return plan;
}

void renderSlices(const RenderRequest& r, const RayCastInputs& in, const SlicingPlan& plan, RenderResult& result,
                  ProgressReporter& progress) {
  std::visit([&](auto* image) { sliceAll(*image, r, in, plan, result, progress); }, r.volume);
}

} // namespace tv
