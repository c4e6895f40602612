#include "Rendering/Illumination/ShMaterials/CoefficientVolumes.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/VolumeSampler.h"
#include "Rendering/VolumeRef.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr float kTermination = 0.95f; ///< the thesis's early ray termination (5.5)
} // namespace

template <typename T>
ShmCoefficients ShmCoefficients::build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup& bricks,
                                       const ShMaterialsSettings& s, ProgressReporter& progress) {
  const Geometry& g = volume.geometry;
  ShmCoefficients out;
  const int bands = std::clamp(s.bands, 1, sh::kBands);
  out.luma = bands * bands;
  out.chroma = s.bleeding ? std::clamp(s.chromaBands, 1, bands) * std::clamp(s.chromaBands, 1, bands) : 0;
  for (int a = 0; a < 3; ++a) {
    const int n = int(g.size[std::size_t(a)]);
    out.size[std::size_t(a)] = std::max(2, int(std::lround((n - 1) * std::clamp(s.resolutionScale, 0.01, 1.0))) + 1);
    out.volumeToGrid[a] = n > 1 ? float(out.size[std::size_t(a)] - 1) / float(n - 1) : 1.f;
    out.spacingMm[a] = g.spacing[a] / double(out.volumeToGrid[a]);
  }
  const int stride = out.stride();
  out.values.assign(out.points() * std::size_t(stride), 0.f);
  out.near.assign(out.points(), 0);

  const std::vector<glm::dvec3> directions = sh::sphereDirections(std::max(1, s.samples));
  const IndexSpace space = IndexSpace::of(g);
  std::vector<glm::vec3> indexDirections, worldDirections;
  std::vector<float> basis;
  for (const glm::dvec3& w : directions) {
    indexDirections.push_back(glm::vec3(space.vector(w)));
    worldDirections.push_back(glm::vec3(w));
    const sh::Coefficients y = sh::evaluate(w);
    for (int i = 0; i < out.luma; ++i) basis.push_back(float(y[std::size_t(i)]));
  }
  // Steps grow geometrically from half the finest spacing, starting one voxel out (as ShVolume).
  const double finest = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  const double length = std::max(0.0, s.rayLengthMm);
  std::vector<float> stepStarts, stepLengths;
  for (double t = finest, h = 0.5 * finest; t < length; t += h, h *= 1.15) {
    stepStarts.push_back(float(t));
    stepLengths.push_back(float(std::min(h, length - t)));
  }
  // A grid point is read only near a visible sample (within two grid spacings: the lookup
  // point one spacing outside, and its cell's corners); farther points need no rays.
  const glm::vec3 reach = 2.f / out.volumeToGrid;
  const float probeStep = float(std::max(1, bricks.size));
  const VolumeSampler<T> sampler(volume);
  const glm::vec3 boxHi(space.boxHi);
  auto inside = [&](const glm::vec3& q) { return q.x >= 0.f && q.y >= 0.f && q.z >= 0.f && q.x <= boxHi.x && q.y <= boxHi.y && q.z <= boxHi.z; };
  auto nearMaterial = [&](const glm::vec3& p) {
    if (!bricks.classData) return true;
    for (float z = -reach.z; z <= reach.z + 1e-3f; z += std::min(probeStep, std::max(reach.z, 1.f)))
      for (float y = -reach.y; y <= reach.y + 1e-3f; y += std::min(probeStep, std::max(reach.y, 1.f)))
        for (float x = -reach.x; x <= reach.x + 1e-3f; x += std::min(probeStep, std::max(reach.x, 1.f))) {
          const glm::vec3 q = glm::clamp(p + glm::vec3(x, y, z), glm::vec3(0.f), boxHi);
          if (!bricks.empty(q)) return true;
        }
    return false;
  };
  tbb::parallel_for(0, out.size[2], [&](int k) {
    std::vector<char> accepted(directions.size());
    for (int j = 0; j < out.size[1]; ++j) {
      if (progress.cancelRequested()) return;
      for (int i = 0; i < out.size[0]; ++i) {
        const std::size_t point = gridIndex(out.size, i, j, k);
        float* c = &out.values[point * std::size_t(stride)];
        const glm::vec3 p = glm::vec3(float(i), float(j), float(k)) / out.volumeToGrid;
        if (!nearMaterial(p)) {
          c[0] = kUnoccludedDc;
          continue;
        }
        out.near[point] = 1;
        // The cut-off of eq. 5.4 from the TF's transparency and the opacity gradient here.
        const float alpha = std::min(1.f, table.lookup(sampler.trilinear(p)).a);
        const glm::vec3 gradient = space.indexGradientToWorld * opacityGradient(sampler, table, p, Interpolation::Trilinear);
        const float norm = glm::length(gradient);
        const glm::vec3 outward = norm > 1e-4f ? -gradient / norm : glm::vec3(0.f);
        const float sinCut = norm > 1e-4f ? std::sin((1.f - alpha) * float(kPi) * 0.5f) : 1.f;
        std::size_t count = 0;
        for (std::size_t d = 0; d < directions.size(); ++d)
          count += (accepted[d] = glm::dot(worldDirections[d], outward) >= -sinCut - 1e-6f) ? 1 : 0;
        if (count == 0) continue;
        const float weight = float(2.0 * kPi * (sinCut + 1.0) / double(count));
        for (std::size_t d = 0; d < directions.size(); ++d) {
          if (!accepted[d]) continue;
          float transmittance = 1.f;
          glm::vec3 colour(0.f);
          for (std::size_t n = 0; n < stepStarts.size() && transmittance > 1.f - kTermination; ++n) {
            const glm::vec3 q = p + indexDirections[d] * (stepStarts[n] + 0.5f * stepLengths[n]);
            if (!inside(q)) break;
            if (bricks.empty(q)) continue;
            const glm::vec4 e = table.lookup(sampler.trilinear(q));
            const float a = correctedOpacity(e.a, stepLengths[n]);
            colour += transmittance * a * glm::vec3(e);
            transmittance *= 1.f - a;
          }
          const float* y = &basis[d * std::size_t(out.luma)];
          if (out.chroma == 0) {
            const float v = transmittance * weight;
            for (int b = 0; b < out.luma; ++b) c[b] += v * y[b];
            continue;
          }
          const glm::vec3 l = (colour + transmittance) * weight;
          const float luma = 0.25f * (l.r + 2.f * l.g + l.b), co = 0.5f * (l.r - l.b), cg = 0.25f * (-l.r + 2.f * l.g - l.b);
          for (int b = 0; b < out.luma; ++b) c[b] += luma * y[b];
          for (int b = 0; b < out.chroma; ++b) {
            c[out.luma + b] += co * y[b];
            c[out.luma + out.chroma + b] += cg * y[b];
          }
        }
      }
    }
  });
  if (progress.cancelRequested()) throw Cancelled();
  return out;
}

glm::vec3 ShmCoefficients::integrate(const glm::vec3& volumeIndex, const std::array<std::array<float, sh::kCoefficients>, 3>& probe) const {
  const glm::vec3 p = volumeIndex * volumeToGrid;
  const float x = std::clamp(p.x, 0.f, float(size[0] - 1)), y = std::clamp(p.y, 0.f, float(size[1] - 1)),
              z = std::clamp(p.z, 0.f, float(size[2] - 1));
  const int i = std::min(int(x), size[0] - 2), j = std::min(int(y), size[1] - 2), k = std::min(int(z), size[2] - 2);
  const float fx = x - float(i), fy = y - float(j), fz = z - float(k);
  // Blend the coefficient vectors of the 8 corners, then integrate once.
  float v[3 * sh::kCoefficients] = {};
  const int n = stride();
  for (int corner = 0; corner < 8; ++corner) {
    const int di = corner & 1, dj = (corner >> 1) & 1, dk = corner >> 2;
    const float w = (di ? fx : 1.f - fx) * (dj ? fy : 1.f - fy) * (dk ? fz : 1.f - fz);
    const float* c = &values[gridIndex(size, i + di, j + dj, k + dk) * std::size_t(n)];
    for (int b = 0; b < n; ++b) v[b] += w * c[b];
  }
  glm::vec3 out(0.f);
  for (int ch = 0; ch < 3; ++ch)
    for (int b = 0; b < luma; ++b) out[ch] += v[b] * probe[std::size_t(ch)][std::size_t(b)];
  if (chroma == 0) return out;
  // R = Y + Co - Cg, G = Y + Cg, B = Y - Co - Cg, over the chroma volumes' bands.
  const float* co = v + luma;
  const float* cg = v + luma + chroma;
  for (int b = 0; b < chroma; ++b) {
    out.r += (co[b] - cg[b]) * probe[0][std::size_t(b)];
    out.g += cg[b] * probe[1][std::size_t(b)];
    out.b += (-co[b] - cg[b]) * probe[2][std::size_t(b)];
  }
  return out;
}

#define TV_INSTANTIATE(T)                                                                                            \
  template ShmCoefficients ShmCoefficients::build<T>(const Image<T>&, const TransferFunctionTable&, const BrickLookup&, \
                                                     const ShMaterialsSettings&, ProgressReporter&);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

} // namespace tv
