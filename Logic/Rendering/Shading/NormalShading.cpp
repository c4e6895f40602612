#include "Rendering/Shading/NormalShading.h"

#include "Rendering/IndexSpace.h"
#include "Rendering/VolumeRef.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tv {

namespace {
float signNotZero(float v) { return v < 0.f ? -1.f : 1.f; }
constexpr float kLast = float(kNormalLevels - 1);
} // namespace

namespace {
/// Every code's direction, decoded once per process (65026 x 12 bytes).
const std::vector<glm::vec3>& decodedNormals() {
  static const std::vector<glm::vec3> all = [] {
    std::vector<glm::vec3> v(kNormalCodes);
    for (std::size_t code = 0; code < kNormalCodes; ++code) v[code] = decodeNormal(std::uint16_t(code));
    return v;
  }();
  return all;
}
} // namespace

std::uint16_t encodeNormal(const glm::vec3& n) {
  const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 0.f) || !std::isfinite(l1)) return kNoNormal;
  float u = n.x / l1, v = n.y / l1;
  if (n.z < 0.f) { // fold the lower hemisphere over the diagonals
    const float fu = (1.f - std::abs(v)) * signNotZero(u), fv = (1.f - std::abs(u)) * signNotZero(v);
    u = fu;
    v = fv;
  }
  // The grid point nearest in the folded square is not always the nearest on the sphere
  // (the fold stretches it up to 2x); of the four around it take the closest direction
  // (Cigolle et al. 2014, "precise" octahedral encoding): worst error 0.95 -> 0.63 deg.
  // The candidates' unit vectors come from the decoded table; n's length scales every dot
  // product alike, so n is not normalised.
  const std::vector<glm::vec3>& directions = decodedNormals();
  const float x = (u * 0.5f + 0.5f) * kLast, y = (v * 0.5f + 0.5f) * kLast;
  const int u0 = std::clamp(int(std::floor(x)), 0, kNormalLevels - 2), v0 = std::clamp(int(std::floor(y)), 0, kNormalLevels - 2);
  std::uint16_t best = 0;
  float bestDot = -std::numeric_limits<float>::infinity();
  for (int dv = 0; dv < 2; ++dv)
    for (int du = 0; du < 2; ++du) {
      const std::uint16_t code = std::uint16_t(u0 + du + kNormalLevels * (v0 + dv));
      const float d = glm::dot(directions[code], n);
      if (d > bestDot) {
        bestDot = d;
        best = code;
      }
    }
  return best;
}

glm::vec3 decodeNormal(std::uint16_t code) {
  if (code >= kNoNormal) return glm::vec3(0.f);
  const float u = float(code % kNormalLevels) / kLast * 2.f - 1.f, v = float(code / kNormalLevels) / kLast * 2.f - 1.f;
  glm::vec3 n(u, v, 1.f - std::abs(u) - std::abs(v));
  if (n.z < 0.f) {
    const float fu = (1.f - std::abs(v)) * signNotZero(u), fv = (1.f - std::abs(u)) * signNotZero(v);
    n.x = fu;
    n.y = fv;
  }
  return glm::normalize(n);
}

namespace {
/// The code of the normal -gradient (index-space central differences taken to the world).
std::uint16_t codeOfGradient(const glm::vec3& indexGradient, const glm::mat3& indexGradientToWorld) {
  const glm::vec3 world = indexGradientToWorld * indexGradient;
  return glm::dot(world, world) > 1e-12f ? encodeNormal(-world) : kNoNormal;
}
} // namespace

template <typename T>
std::uint16_t voxelNormalCode(const VolumeSampler<T>& s, const glm::mat3& indexGradientToWorld, int i, int j, int k) {
  auto at = [&](int a, int b, int c) { return s.at(std::clamp(a, 0, s.nx - 1), std::clamp(b, 0, s.ny - 1), std::clamp(c, 0, s.nz - 1)); };
  const glm::vec3 g(0.5f * (at(i + 1, j, k) - at(i - 1, j, k)), 0.5f * (at(i, j + 1, k) - at(i, j - 1, k)),
                    0.5f * (at(i, j, k + 1) - at(i, j, k - 1)));
  return codeOfGradient(g, indexGradientToWorld);
}

template <typename T>
NormalVolume NormalVolume::build(const Image<T>& volume) {
  NormalVolume n;
  n.size = volume.geometry.size;
  n.codes.resize(volume.voxels.size());
  const VolumeSampler<T> sampler(volume);
  const glm::mat3 toWorld = IndexSpace::of(volume.geometry).indexGradientToWorld;
  const int nx = sampler.nx, ny = sampler.ny, nz = sampler.nz;
  const std::size_t sy = sampler.strideY, sz = sampler.strideZ;
  tbb::parallel_for(0, nz, [&](int k) {
    std::uint16_t* out = n.codes.data() + std::size_t(k) * sz;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++out) {
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) {
          *out = voxelNormalCode(sampler, toWorld, i, j, k); // clamped at the border
          continue;
        }
        // Inside, the same differences without clamping.
        const T* v = sampler.voxels + (out - n.codes.data());
        const glm::vec3 g(0.5f * (float(v[1]) - float(v[-1])), 0.5f * (float(v[sy]) - float(v[-std::ptrdiff_t(sy)])),
                          0.5f * (float(v[sz]) - float(v[-std::ptrdiff_t(sz)])));
        *out = codeOfGradient(g, toWorld);
      }
  });
  return n;
}


ShadingTable ShadingTable::build(const std::vector<ShadingLight>& lights, const glm::vec3& toEye, const BlinnPhongSettings& s) {
  ShadingTable t;
  t.ambient = float(s.ambient);
  t.grey = std::all_of(lights.begin(), lights.end(), [](const ShadingLight& l) { return l.color.r == l.color.g && l.color.g == l.color.b; });
  if (t.grey) t.greyRows.assign(kNormalCodes, Row{0.f, 0.f, 0.f, 0.f});
  else t.entries.resize(kNormalCodes);
  std::vector<glm::vec3> halves;
  for (const ShadingLight& l : lights) halves.push_back(glm::normalize(l.toLight + toEye));
  const std::vector<glm::vec3>& normals = decodedNormals();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kNormalCodes - 1, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t code = range.begin(); code != range.end(); ++code) {
      glm::vec3 n = normals[code];
      if (glm::dot(n, toEye) < 0.f) n = -n; // light the side facing the viewer
      glm::vec3 diffuse(0.f), specular(0.f);
      for (std::size_t i = 0; i < lights.size(); ++i) {
        const float d = std::max(0.f, glm::dot(n, lights[i].toLight));
        if (!(d > 0.f)) continue; // the light is behind the surface: no diffuse, no specular
        const float sp = shininessPower(std::max(0.f, glm::dot(n, halves[i])), s.shininess);
        diffuse += float(s.diffuse) * d * lights[i].color;
        specular += float(s.specular) * sp * lights[i].color;
      }
      if (t.grey) t.greyRows[code] = Row{diffuse.r, specular.r, 1.f, 0.f};
      else t.entries[code] = Entry{{diffuse.r, diffuse.g, diffuse.b, 1.f}, {specular.r, specular.g, specular.b, 0.f}};
    }
  });
  return t; // the last row, kNoNormal, stays zero: ambient only, and no weight
}

#define TV_INSTANTIATE(T)                                                                                              \
  template NormalVolume NormalVolume::build<T>(const Image<T>&);                                                     \
  template std::uint16_t voxelNormalCode<T>(const VolumeSampler<T>&, const glm::mat3&, int, int, int);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

} // namespace tv
