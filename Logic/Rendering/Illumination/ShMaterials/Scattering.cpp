#include "Rendering/Illumination/ShMaterials/Scattering.h"

#include "Core/Error.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/VolumeSampler.h"
#include "Rendering/VolumeRef.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
struct Kernel {
  std::vector<glm::ivec3> offsets;
  std::vector<glm::vec3> weights; ///< per channel, each channel's weights summing to 1
};

Kernel dipoleKernel(const DipoleMedium& medium, const glm::dvec3& spacing, double radius) {
  Kernel k;
  const glm::ivec3 reach(int(radius / spacing.x), int(radius / spacing.y), int(radius / spacing.z));
  glm::dvec3 sum(0.0);
  std::vector<glm::dvec3> raw;
  for (int z = -reach.z; z <= reach.z; ++z)
    for (int y = -reach.y; y <= reach.y; ++y)
      for (int x = -reach.x; x <= reach.x; ++x) {
        const double r = glm::length(glm::dvec3(x, y, z) * spacing);
        if (r > radius + 1e-9) continue;
        k.offsets.push_back({x, y, z});
        raw.push_back(dipoleProfile(medium, r));
        sum += raw.back();
      }
  for (const glm::dvec3& w : raw) k.weights.push_back(glm::vec3(w / sum));
  return k;
}
} // namespace

bool materialsScatter(const std::vector<ProjectedMaterial>& materials) {
  for (const ProjectedMaterial& m : materials)
    if (m.medium >= 0 || m.g != 0.0) return true;
  return false;
}

ShmCoefficients scatterCoefficients(const ShmCoefficients& lmi, const std::vector<ProjectedMaterial>& materials,
                                    const std::vector<std::uint8_t>& materialIndex, double radiusMm, ProgressReporter& progress) {
  ShmCoefficients out = lmi;
  std::vector<Kernel> kernels(materials.size());
  for (std::size_t m = 0; m < materials.size(); ++m)
    if (materials[m].medium >= 0) kernels[m] = dipoleKernel(dipoleMedia()[std::size_t(materials[m].medium)], lmi.spacingMm, radiusMm);
  const int luma = lmi.luma, chroma = lmi.chroma, stride = lmi.stride();
  const glm::ivec3 size(lmi.size[0], lmi.size[1], lmi.size[2]);
  tbb::parallel_for(0, size.z, [&](int k) {
    std::vector<float> sum(std::size_t(3 * stride));
    glm::vec3 total;
    for (int j = 0; j < size.y; ++j) {
      if (progress.cancelRequested()) return;
      for (int i = 0; i < size.x; ++i) {
        const std::size_t point = gridIndex(lmi.size, i, j, k);
        if (!lmi.near[point]) continue;
        const std::size_t m = materialIndex.empty() ? 0 : materialIndex[point];
        float* result = &out.values[point * std::size_t(stride)];
        const Kernel& kernel = kernels[m];
        if (!kernel.offsets.empty()) {
          // Per channel c, the weighted sums of the Y, Co and Cg coefficient vectors.
          std::fill(sum.begin(), sum.end(), 0.f);
          total = glm::vec3(0.f);
          for (std::size_t n = 0; n < kernel.offsets.size(); ++n) {
            const glm::ivec3 q = glm::ivec3(i, j, k) + kernel.offsets[n];
            if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= size.x || q.y >= size.y || q.z >= size.z) continue;
            const float* v = &lmi.values[gridIndex(lmi.size, q.x, q.y, q.z) * std::size_t(stride)];
            const glm::vec3 w = chroma == 0 ? glm::vec3((kernel.weights[n].r + kernel.weights[n].g + kernel.weights[n].b) / 3.f)
                                            : kernel.weights[n];
            total += w;
            for (int c = 0; c < 3; ++c)
              for (int b = 0; b < stride; ++b) sum[std::size_t(c * stride + b)] += w[c] * v[b];
          }
          // Back to Y, Co, Cg from each channel's own blur: R = Y + Co - Cg, G = Y + Cg, B = Y - Co - Cg.
          const float* sr = &sum[0];
          const float* sg = &sum[std::size_t(stride)];
          const float* sb = &sum[std::size_t(2 * stride)];
          for (int b = 0; b < luma; ++b) {
            const bool c = b < chroma;
            const float r = (sr[b] + (c ? sr[luma + b] - sr[luma + chroma + b] : 0.f)) / total.r;
            const float g = (sg[b] + (c ? sg[luma + chroma + b] : 0.f)) / total.g;
            const float bl = (sb[b] + (c ? -sb[luma + b] - sb[luma + chroma + b] : 0.f)) / total.b;
            result[b] = chroma == 0 ? r : 0.25f * (r + 2.f * g + bl);
            if (c) {
              result[luma + b] = 0.5f * (r - bl);
              result[luma + chroma + b] = 0.25f * (-r + 2.f * g - bl);
            }
          }
        }
        if (materials[m].g != 0.0) {
          // A zonal phase function convolves: band l scales by sqrt(4 pi / (2l + 1)) z_l = g^l.
          for (int b = 0; b < stride; ++b) {
            const int local = b < luma ? b : (b - luma) % chroma;
            const int l = int(std::sqrt(float(local) + 0.5f));
            result[b] *= float(std::pow(materials[m].g, l));
          }
        }
      }
    }
  });
  if (progress.cancelRequested()) throw Cancelled();
  return out;
}

template <typename T>
std::vector<std::uint8_t> gridMaterials(const Image<T>& volume, const ShmCoefficients& lmi, const std::vector<ProjectedMaterial>& materials) {
  std::vector<std::uint8_t> out(lmi.points(), 0);
  const VolumeSampler<T> sampler(volume);
  tbb::parallel_for(0, lmi.size[2], [&](int k) {
    for (int j = 0; j < lmi.size[1]; ++j)
      for (int i = 0; i < lmi.size[0]; ++i)
        out[gridIndex(lmi.size, i, j, k)] =
            std::uint8_t(materialAt(materials, sampler.trilinear(glm::vec3(float(i), float(j), float(k)) / lmi.volumeToGrid)));
  });
  return out;
}

#define TV_INSTANTIATE(T) \
  template std::vector<std::uint8_t> gridMaterials<T>(const Image<T>&, const ShmCoefficients&, const std::vector<ProjectedMaterial>&);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

} // namespace tv
