#include "Rendering/Illumination/Slicing/SliceRenderer.h"

#include "Rendering/Compositing.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayBox.h"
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

/// A 2D buffer of light (or of visibility) that reads 1 outside its grid.
struct LightBuffer {
  int nu = 0, nv = 0;
  std::vector<float> values;
  float at(float a, float b) const {
    if (!(a >= 0.f) || !(b >= 0.f) || a > float(nu - 1) || b > float(nv - 1)) return 1.f;
    const int a0 = std::min(int(a), nu - 2), b0 = std::min(int(b), nv - 2);
    const float fa = a - float(a0), fb = b - float(b0);
    const float* row0 = &values[std::size_t(b0) * std::size_t(nu) + std::size_t(a0)];
    const float* row1 = row0 + nu;
    return (row0[0] * (1 - fa) + row0[1] * fa) * (1 - fb) + (row1[0] * (1 - fa) + row1[1] * fa) * fb;
  }
};

/// The cone gather of one slice: the mean of bilinear reads at disk offsets, folded into
/// one small kernel of texel weights (the same sum, with a quarter of the reads or fewer).
struct BlurKernel {
  struct Tap {
    int da, db;
    float weight;
  };
  std::vector<Tap> taps;
  int reach = 0; ///< largest |da|, |db|
  bool empty() const { return taps.empty(); }

  static BlurKernel of(const std::vector<glm::dvec2>& disk, double radius) {
    std::map<std::pair<int, int>, double> weights;
    for (const glm::dvec2& d : disk) {
      const glm::dvec2 o = d * radius;
      const int a0 = int(std::floor(o.x)), b0 = int(std::floor(o.y));
      const double fa = o.x - a0, fb = o.y - b0, w = 1.0 / double(disk.size());
      weights[{a0, b0}] += w * (1 - fa) * (1 - fb);
      weights[{a0 + 1, b0}] += w * fa * (1 - fb);
      weights[{a0, b0 + 1}] += w * (1 - fa) * fb;
      weights[{a0 + 1, b0 + 1}] += w * fa * fb;
    }
    BlurKernel k;
    for (const auto& [offset, weight] : weights) {
      if (weight <= 0) continue;
      k.taps.push_back({offset.first, offset.second, float(weight)});
      k.reach = std::max({k.reach, std::abs(offset.first), std::abs(offset.second)});
    }
    return k;
  }
  /// One row of `to` from `from`; texels outside the buffer read 1 (unattenuated light).
  void applyRow(const LightBuffer& from, LightBuffer& to, int b) const {
    const int nu = from.nu, nv = from.nv;
    float* out = &to.values[std::size_t(b) * std::size_t(nu)];
    const bool rowsInside = b - reach >= 0 && b + reach < nv;
    for (int a = 0; a < nu; ++a) {
      float sum = 0.f;
      if (rowsInside && a - reach >= 0 && a + reach < nu) {
        const float* centre = &from.values[std::size_t(b) * std::size_t(nu) + std::size_t(a)];
        for (const Tap& t : taps) sum += t.weight * centre[std::ptrdiff_t(t.db) * nu + t.da];
      } else {
        for (const Tap& t : taps) {
          const int x = a + t.da, y = b + t.db;
          sum += t.weight * (x < 0 || y < 0 || x >= nu || y >= nv ? 1.f : from.values[std::size_t(y) * std::size_t(nu) + std::size_t(x)]);
        }
      }
      out[a] = sum;
    }
  }
};

/// One pixel's ray, in the slice parameterisation: the sample on slice s is at index-space
/// q = start + s * perSlice; `first..last` are the slices inside the box (last < first: none).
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
  LightBuffer arriving, transmitted;
  arriving.nu = transmitted.nu = int(std::ceil((uHi - uLo) / tau)) + 2;
  arriving.nv = transmitted.nv = int(std::ceil((vHi - vLo) / tau)) + 2;
  arriving.values.assign(std::size_t(arriving.nu) * std::size_t(arriving.nv), 1.f);
  transmitted.values = arriving.values;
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

  // Pixels.
  result.allocate(r.width, r.height);
  const std::size_t pixelCount = result.color.size();
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const bool frontToBack = glm::dot(r.camera.forward(), n) < 0.0;
  std::vector<PixelSlices> pixels(pixelCount);
  const glm::dvec3 qEye = space.point(rays.eye);
  const double eyeD = glm::dot(rays.eye, n);
  tbb::parallel_for(0, r.height, [&](int y) {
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
  result.workingBytes = pixels.size() * sizeof(PixelSlices) + 2 * arriving.values.size() * sizeof(float);

  const VolumeSampler<T> sampler(volume);
  const BrickLookup bricks(in.bricks, in.brickClasses);
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  const glm::vec3 boxHi(space.boxHi);
  auto inside = [&](const glm::vec3& q) {
    return q.x >= 0.f && q.y >= 0.f && q.z >= 0.f && q.x <= boxHi.x && q.y <= boxHi.y && q.z <= boxHi.z;
  };
  const float surface = float(r.rayCast.surfaceOpacity), termination = float(r.rayCast.earlyTerminationOpacity);
  std::vector<std::uint64_t> rowSamples(std::size_t(r.height), 0);

  for (int s = 0; s < slices; ++s) {
    if (progress.cancelRequested()) throw Cancelled();
    // 1. View: each pixel's sample on this slice, lit by the light arriving at the slice.
    tbb::parallel_for(0, r.height, [&](int y) {
      std::uint64_t count = 0;
      for (int x = 0; x < r.width; ++x) {
        const std::size_t i = result.index(x, y);
        PixelSlices& p = pixels[i];
        if (s < p.first || s > p.last) continue;
        const glm::vec3 q = p.start + p.perSlice * float(s);
        if (bricks.empty(q)) continue;
        const float value = sampler.sample(q, r.rayCast.interpolation);
        ++count;
        const glm::vec4 classified = in.table->lookup(value);
        const float alpha = correctedOpacity(classified.a, p.segmentMm);
        if (!(alpha > 0.f)) continue;
        const float light = arriving.at(glm::dot(aFromIndex, q) + aOffset, glm::dot(bFromIndex, q) + bOffset);
        glm::vec3 rgb(classified);
        if (plan.phong) {
          const glm::vec3 gradient = in.gradients ? in.gradients->trilinear(q) : opacityGradient(sampler, *in.table, q, r.rayCast.interpolation);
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
          if (c.a >= termination) p.last = -1; // early ray termination
        } else {
          c = glm::vec4(rgb * alpha, alpha) + (1.f - alpha) * c; // "over", back to front
        }
      }
      rowSamples[std::size_t(y)] += count;
    });
    // 2. Light: attenuate each texel's light by this slice, then gather the cone for the next.
    const double lambda0 = sliceD(s) / lightDotNormal - normalBase;
    tbb::parallel_for(0, arriving.nv, [&](int b) {
      // Along a row the texel's point moves on a line: only the part inside the box attenuates.
      const glm::dvec3 rowStart = texelBase + texelB * double(b) + qLight * (lambda0 - normalB * b);
      const glm::dvec3 rowStep = texelA - qLight * normalA;
      const RaySpan inBox = intersectBox(rowStart, rowStep, glm::dvec3(0.0), space.boxHi);
      const int aLo = inBox.empty() ? 1 : std::max(0, int(std::ceil(inBox.enter)));
      const int aHi = inBox.empty() ? 0 : std::min(arriving.nu - 1, int(std::floor(inBox.exit)));
      const std::size_t row = std::size_t(b) * std::size_t(arriving.nu);
      std::copy(arriving.values.begin() + std::ptrdiff_t(row), arriving.values.begin() + std::ptrdiff_t(row + std::size_t(arriving.nu)),
                transmitted.values.begin() + std::ptrdiff_t(row));
      for (int a = aLo; a <= aHi; ++a) {
        const glm::vec3 q(rowStart + rowStep * double(a));
        if (!inside(q) || bricks.empty(q)) continue;
        const float alpha = lightTable.lookup(sampler.trilinear(q)).a;
        transmitted.values[row + std::size_t(a)] *= 1.f - alpha;
      }
    });
    if (blur.empty()) {
      std::swap(arriving.values, transmitted.values);
    } else {
      tbb::parallel_for(0, arriving.nv, [&](int b) { blur.applyRow(transmitted, arriving, b); });
    }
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
          if (bricks.empty(q)) continue;
          const float alpha = correctedOpacity(in.table->lookup(sampler.sample(q, r.rayCast.interpolation)).a, p.segmentMm);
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
