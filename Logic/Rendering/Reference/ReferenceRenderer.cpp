#include "Rendering/Reference/ReferenceRenderer.h"

#include "Core/Error.h"
#include "Rendering/RayBox.h"
#include "Rendering/Reference/ReferenceKernel.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/AuxiliaryVolumes.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

namespace tv::reference {

namespace {

template <typename T>
void renderWith(const Image<T>& volume, const RenderRequest& r, const ReferenceSettings& s, RenderResult& out,
                ProgressReporter& progress) {
  const TransferFunctionTable table = referenceTable(r);
  const LightDefinition light = lightDefinition(r);
  const ReferenceKernel<T> kernel(volume, table, light, s);
  const std::unique_ptr<const SampleShading> shading = light.shading ? light.shading(r, s) : nullptr;
  const IndexSpace& space = kernel.space();
  const VolumeSampler<T>& sampler = kernel.sampler();
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  const glm::vec3 toEye(-r.camera.forward());
  const Camera::PixelRays rays = r.camera.pixelRays(r.width, r.height);
  const glm::dvec3 qEye = space.point(rays.eye);
  const double step = s.viewStepMm;
  const float surface = float(r.rayCast.surfaceOpacity);
  std::atomic<std::uint64_t> samples{0};
  tbb::parallel_for(0, r.height, [&](int y) {
    if (progress.cancelRequested()) return;
    std::uint64_t count = 0;
    for (int x = 0; x < r.width; ++x) {
      const std::size_t pixel = out.index(x, y);
      const Ray ray = rays(x, y);
      const glm::dvec3 qDirection = space.vector(ray.direction);
      const RaySpan span = intersectBox(qEye, qDirection, glm::dvec3(0.0), space.boxHi);
      if (span.empty() || !std::isfinite(span.exit)) continue;
      glm::vec4 c(0.f);
      std::uint64_t k = 0;
      for (double t = span.enter; t < span.exit && c.a < 0.999f; t += step, ++k) {
        const double length = std::min(step, span.exit - t);
        const glm::dvec3 q = qEye + qDirection * (t + 0.5 * length);
        const float value = sampler.trilinear(glm::vec3(q));
        const glm::vec4 classified = table.lookup(value);
        const float alpha = correctedOpacity(classified.a, float(length));
        if (!(alpha > 0.f)) continue;
        ++count;
        const float factor = shading ? 1.f : float(kernel.light(q, pixel * 1000003ull + k));
        glm::vec3 rgb(classified);
        if (shading) {
          rgb = shading->shade(q, value, rgb, glm::dvec3(ray.direction), pixel * 1000003ull + k);
        } else if (light.blinnPhong) {
          const glm::vec3 p(q);
          glm::vec3 g;
          if (light.opacityGradient) {
            g = opacityGradient(sampler, table, p, Interpolation::Trilinear);
          } else {
            auto at = [&](float dx, float dy, float dz) { return sampler.trilinear(p + glm::vec3(dx, dy, dz)); };
            g = 0.5f * glm::vec3(at(1, 0, 0) - at(-1, 0, 0), at(0, 1, 0) - at(0, -1, 0), at(0, 0, 1) - at(0, 0, -1));
          }
          rgb = shadeBlinnPhong(rgb, space.indexGradientToWorld * g, toEye, lights, r.phong, glm::vec3(factor));
        } else {
          rgb *= factor;
          if (light.integral == LightIntegral::DiskAndSphere && !lights.empty()) rgb *= lights.front().color;
        }
        const float before = c.a;
        compositeFrontToBack(c, rgb, alpha);
        if (before < surface && c.a >= surface) {
          out.depth[pixel] = float(t + 0.5 * length);
          out.firstHit[pixel] = glm::vec3(ray.origin + ray.direction * (t + 0.5 * length));
        }
      }
      out.color[pixel] = c;
    }
    samples += count;
  });
  if (progress.cancelRequested()) throw Cancelled();
  out.samples = samples;
}

} // namespace

RenderResult renderReference(const RenderRequest& r, const ReferenceSettings& s, ProgressReporter& progress) {
  if (volumeEmpty(r.volume)) throw std::logic_error("reference: no volume");
  RenderResult out;
  out.allocate(r.width, r.height);
  out.model = "reference";
  std::visit([&](auto* image) { renderWith(*image, r, s, out, progress); }, r.volume);
  return out;
}

double rmse(const RenderResult& a, const RenderResult& b) {
  if (a.color.size() != b.color.size()) throw std::logic_error("rmse: images of different sizes");
  double sum = 0;
  for (std::size_t n = 0; n < a.color.size(); ++n) {
    const glm::vec3 d = glm::vec3(a.color[n]) - glm::vec3(b.color[n]);
    sum += double(glm::dot(d, d));
  }
  return a.color.empty() ? 0.0 : std::sqrt(sum / (3.0 * double(a.color.size())));
}

namespace {

/// a += w * b over colour (depth and first hits stay a's: the same view rays).
void accumulate(RenderResult& a, const RenderResult& b, float wa, float wb) {
  for (std::size_t n = 0; n < a.color.size(); ++n) a.color[n] = a.color[n] * wa + b.color[n] * wb;
  a.samples += b.samples;
}

} // namespace

ConvergenceEstimate convergedReference(const RenderRequest& r, const ReferenceSettings& s, ProgressReporter& progress) {
  ConvergenceEstimate e;
  const LightIntegral integral = lightDefinition(r).integral;
  if (integral == LightIntegral::One || integral == LightIntegral::LightRay) { // no random directions: nothing to converge
    e.image = renderReference(r, s, progress);
    return e;
  }
  ReferenceSettings pair = s;
  pair.directions = std::max(1, s.directions);
  std::uint64_t seed = s.seed;
  for (;;) {
    pair.seed = mix(seed++);
    const RenderResult a = renderReference(r, pair, progress);
    pair.seed = mix(seed++);
    RenderResult b = renderReference(r, pair, progress);
    e.differenceRmse = rmse(a, b);
    accumulate(b, a, 0.5f, 0.5f); // b = the pair's mean
    const double pairNoise = 0.5 * e.differenceRmse;
    if (e.directions == 0) {
      e.image = std::move(b);
      e.noiseRmse = pairNoise;
    } else { // weigh the pairs by their directions; noise variances add with the weights squared
      const double wOld = double(e.directions) / double(e.directions + 2 * pair.directions), wNew = 1.0 - wOld;
      accumulate(e.image, b, float(wOld), float(wNew));
      e.noiseRmse = std::sqrt(wOld * wOld * e.noiseRmse * e.noiseRmse + wNew * wNew * pairNoise * pairNoise);
    }
    e.directions += 2 * pair.directions;
    if (!(s.targetNoise > 0) || e.noiseRmse <= s.targetNoise || e.directions + 4 * pair.directions > s.maxDirections) break;
    pair.directions *= 2;
  }
  return e;
}

} // namespace tv::reference
