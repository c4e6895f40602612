#include "Rendering/Illumination/ShadowVolume/LightVolume.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace tv {

template <typename T>
LightVolume LightVolume::build(const Image<T>& volume, const TransferFunctionTable& table, const glm::dvec3& toLightIndex,
                               const Geometry& g, const ShadowVolumeSettings& s, ProgressReporter& progress) {
  LightVolume lv;
  for (int a = 0; a < 3; ++a) {
    const int n = int(g.size[std::size_t(a)]);
    lv.size[std::size_t(a)] = std::max(2, int(std::lround((n - 1) * s.resolutionScale)) + 1);
    lv.volumeToLight[a] = n > 1 ? float(lv.size[std::size_t(a)] - 1) / float(n - 1) : 1.f;
  }
  const std::size_t count = std::size_t(lv.size[0]) * std::size_t(lv.size[1]) * std::size_t(lv.size[2]);
  lv.light.assign(count, glm::vec3(1.f));
  std::vector<glm::vec3> transmitted(count, glm::vec3(1.f));
  const glm::vec3 absorbed = glm::vec3(1.f) - glm::clamp(glm::vec3(s.scatteringColor), 0.f, 1.f);

  // The direction light travels, in light-volume index space; slices along its main axis.
  const glm::dvec3 travel = -toLightIndex * glm::dvec3(lv.volumeToLight);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(travel[a]) > std::abs(travel[axis])) axis = a;
  if (!(std::abs(travel[axis]) > 0)) return lv;
  const glm::dvec3 perSlice = travel / std::abs(travel[axis]); // one slice along `axis`
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  // Path length (mm) between slices, for the opacity correction.
  const glm::dvec3 perSliceVolume = perSlice / glm::dvec3(lv.volumeToLight);
  const float pathMm = float(glm::length(g.direction * (g.spacing * perSliceVolume)));
  const double radius = std::tan(glm::radians(s.coneAngleDeg)) * glm::length(perSlice);
  std::vector<glm::dvec2> cone{glm::dvec2(0.0)};
  for (int k = 1; k < s.coneSamples; ++k) {
    const double angle = 2.0 * 3.14159265358979323846 * k / (s.coneSamples - 1);
    cone.push_back(radius * glm::dvec2(std::cos(angle), std::sin(angle)));
  }
  const VolumeSampler<T> sampler(volume);
  // The opacity of one slice-to-slice path, tabulated once: correctedOpacity's double log1p
  // and expm1 per voxel were the largest item of the build's profile.
  TransferFunctionTable pathTable = table;
  for (glm::vec4& e : pathTable.entries) e.a = correctedOpacity(e.a, pathMm);
  const TransferFunctionTable::View pathView(pathTable);
  auto index = [&](int i, int j, int k) {
    return std::size_t(i) + std::size_t(lv.size[0]) * (std::size_t(j) + std::size_t(lv.size[1]) * std::size_t(k));
  };
  auto at3 = [&](int a, int b, int slice) {
    int p[3];
    p[axis] = slice;
    p[u] = a;
    p[v] = b;
    return index(p[0], p[1], p[2]);
  };
  // Transmitted light of the previous slice at fractional (a, b); outside the box light is full.
  auto previous = [&](int slice, double a, double b) -> glm::vec3 {
    if (a < 0 || b < 0 || a > lv.size[std::size_t(u)] - 1 || b > lv.size[std::size_t(v)] - 1) return glm::vec3(1.f);
    const int a0 = std::min(int(a), lv.size[std::size_t(u)] - 2), b0 = std::min(int(b), lv.size[std::size_t(v)] - 2);
    const float fa = float(a - a0), fb = float(b - b0);
    const glm::vec3 t00 = transmitted[at3(a0, b0, slice)], t10 = transmitted[at3(a0 + 1, b0, slice)];
    const glm::vec3 t01 = transmitted[at3(a0, b0 + 1, slice)], t11 = transmitted[at3(a0 + 1, b0 + 1, slice)];
    return (t00 * (1 - fa) + t10 * fa) * (1 - fb) + (t01 * (1 - fa) + t11 * fa) * fb;
  };
  const int slices = lv.size[std::size_t(axis)];
  const int first = travel[axis] > 0 ? 0 : slices - 1, stepDirection = travel[axis] > 0 ? 1 : -1;
  // The cone's bilinear reads sit at the same fractional offsets from every voxel: folded
  // into one kernel of texel weights (at most 4 per cone sample, shared ones merged), read
  // through fixed memory offsets wherever every tap lies inside the slice; voxels at the
  // slice's edge take the reads one by one (light outside the box is full).
  struct Tap {
    std::ptrdiff_t offset;
    float weight;
  };
  std::vector<Tap> taps;
  int daLo = 0, daHi = 0, dbLo = 0, dbHi = 0;
  {
    std::map<std::pair<int, int>, double> weights;
    for (const glm::dvec2& o : cone) {
      const double x = -perSlice[u] + o.x, y = -perSlice[v] + o.y;
      const int a0 = int(std::floor(x)), b0 = int(std::floor(y));
      const double fa = x - a0, fb = y - b0, w = 1.0 / double(cone.size());
      weights[{a0, b0}] += w * (1 - fa) * (1 - fb);
      weights[{a0 + 1, b0}] += w * fa * (1 - fb);
      weights[{a0, b0 + 1}] += w * (1 - fa) * fb;
      weights[{a0 + 1, b0 + 1}] += w * fa * fb;
    }
    const std::ptrdiff_t strides[3] = {1, std::ptrdiff_t(lv.size[0]), std::ptrdiff_t(lv.size[0]) * std::ptrdiff_t(lv.size[1])};
    for (const auto& [ab, weight] : weights) {
      daLo = std::min(daLo, ab.first), daHi = std::max(daHi, ab.first), dbLo = std::min(dbLo, ab.second), dbHi = std::max(dbHi, ab.second);
      if (weight > 0) taps.push_back({ab.first * strides[u] + ab.second * strides[v] - stepDirection * strides[axis], float(weight)});
    }
  }
  const int sizeU = lv.size[std::size_t(u)], sizeV = lv.size[std::size_t(v)];
  for (int n = 0; n < slices; ++n) {
    if (progress.cancelRequested()) throw Cancelled();
    const int slice = first + n * stepDirection;
    tbb::parallel_for(0, lv.size[std::size_t(v)], [&](int b) {
      for (int a = 0; a < lv.size[std::size_t(u)]; ++a) {
        glm::vec3 arriving(1.f);
        if (n > 0) {
          if (a + daLo >= 0 && a + daHi < sizeU && b + dbLo >= 0 && b + dbHi < sizeV) {
            const glm::vec3* here = &transmitted[at3(a, b, slice)];
            arriving = glm::vec3(0.f);
            for (const Tap& t : taps) arriving += t.weight * here[t.offset];
          } else {
            glm::vec3 sum(0.f);
            for (const glm::dvec2& o : cone) sum += previous(slice - stepDirection, a - perSlice[u] + o.x, b - perSlice[v] + o.y);
            arriving = sum / float(cone.size());
          }
        }
        int p[3];
        p[axis] = slice;
        p[u] = a;
        p[v] = b;
        const glm::vec3 volumeIndex = glm::vec3(float(p[0]), float(p[1]), float(p[2])) / lv.volumeToLight;
        const float alpha = pathView.lookup(sampler.trilinear(volumeIndex)).a;
        const std::size_t i = index(p[0], p[1], p[2]);
        lv.light[i] = arriving;
        transmitted[i] = arriving * (1.f - alpha * absorbed);
      }
    });
  }
  return lv;
}

glm::vec3 LightVolume::at(const glm::vec3& volumeIndex) const {
  return trilinearGrid(size, volumeIndex * volumeToLight, [&](int i, int j, int k) { return light[gridIndex(size, i, j, k)]; });
}

template LightVolume LightVolume::build<float>(const Image<float>&, const TransferFunctionTable&, const glm::dvec3&, const Geometry&,
                                               const ShadowVolumeSettings&,
                                               ProgressReporter&);
template LightVolume LightVolume::build<std::uint8_t>(const Image<std::uint8_t>&, const TransferFunctionTable&, const glm::dvec3&,
                                                      const Geometry&, const ShadowVolumeSettings&,
                                               ProgressReporter&);
template LightVolume LightVolume::build<std::uint16_t>(const Image<std::uint16_t>&, const TransferFunctionTable&, const glm::dvec3&,
                                                       const Geometry&, const ShadowVolumeSettings&,
                                               ProgressReporter&);
template LightVolume LightVolume::build<std::int16_t>(const Image<std::int16_t>&, const TransferFunctionTable&, const glm::dvec3&,
                                                      const Geometry&, const ShadowVolumeSettings&,
                                               ProgressReporter&);

} // namespace tv
