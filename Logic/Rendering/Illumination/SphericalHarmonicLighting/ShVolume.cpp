#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"

#include "Rendering/Illumination/SphericalHarmonicLighting/VisibilityRays.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/Illumination/Slicing/OpticalDepthTable.h"
#include "Rendering/Illumination/Slicing/SliceRenderer.h"
#include "Rendering/VolumeSampler.h"
#include "Rendering/VolumeRef.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

namespace tv {

template <typename T>
ShVolume ShVolume::build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup& bricks,
                         const SphericalHarmonicsSettings& s, ProgressReporter& progress, const CellOccupancy* cells) {
  const Geometry& g = volume.geometry;
  ShVolume out;
  const int bands = std::clamp(s.bands, 1, sh::kBands);
  out.coefficients = bands * bands;
  for (int a = 0; a < 3; ++a) {
    const int n = int(g.size[std::size_t(a)]);
    out.size[std::size_t(a)] = std::max(2, int(std::lround((n - 1) * std::clamp(s.resolutionScale, 0.01, 1.0))) + 1);
    out.volumeToSh[a] = n > 1 ? float(out.size[std::size_t(a)] - 1) / float(n - 1) : 1.f;
  }
  const std::size_t points = std::size_t(out.size[0]) * std::size_t(out.size[1]) * std::size_t(out.size[2]);
  out.values.resize(points * std::size_t(out.coefficients)); // zeros from untouched pages, written in the parallel loop

  // The same directions at every point, with their basis values: a fixed set keeps
  // neighbouring points consistent (no noise between them).
  const std::vector<glm::dvec3> directions = sh::sphereDirections(std::max(1, s.samples));
  const IndexSpace space = IndexSpace::of(g);
  std::vector<glm::vec3> indexDirections;
  std::vector<float> basis;
  for (const glm::dvec3& w : directions) {
    indexDirections.push_back(glm::vec3(space.vector(w)));
    const sh::Coefficients y = sh::evaluate(w);
    for (int i = 0; i < out.coefficients; ++i) basis.push_back(float(y[std::size_t(i)]));
  }
  const float weight = float(4.0 * 3.14159265358979323846 / double(directions.size()));
  // Steps grow geometrically from a quarter of the finest spacing; each starts one voxel out
  // so a point does not occlude itself.
  const double finest = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  const double first = 0.5 * finest, growth = 1.15, length = std::max(0.0, s.rayLengthMm);
  std::vector<double> stepStarts, stepLengths;
  for (double t = finest, h = first; t < length; t += h, h *= growth) {
    stepStarts.push_back(t);
    stepLengths.push_back(std::min(h, length - t));
  }
  const VolumeSampler<T> sampler(volume);
  const glm::vec3 boxHi(space.boxHi);
  // Profile (perf and counters, tv_slice_model_benchmark Build/spherical_harmonics, issue 20):
  // 63.6 M steps, 20.8 M of them in empty bricks and 5.8 M more interpolated to zero opacity;
  // the cell bits (one load) skip both without the brick lookup's conversions.
  const std::uint64_t* cellBits = cells && !cells->bits.empty() ? cells->bits.data() : nullptr;

  // Profile (perf, tv_slice_model_benchmark Build/spherical_harmonics): 33 % of the build was
  // libm's expm1 + log1p of the per-step opacity correction. Transmittance is a product of
  // (1 - alpha)^length = exp(-sigma length) with sigma = -log1p(-alpha) per mm: the optical
  // depth per mm is tabulated once and summed along the ray, one exp per ray
  // (OpticalDepthTable); a ray stops where the transmittance would fall below 1e-3.
  const OpticalDepthTable opticalDepth(table);
  const float stopDepth = float(-std::log(1e-3));
  std::vector<float> stepMiddles, stepLengthsF;
  for (std::size_t n = 0; n < stepStarts.size(); ++n) {
    stepMiddles.push_back(float(stepStarts[n] + 0.5 * stepLengths[n]));
    stepLengthsF.push_back(float(stepLengths[n]));
  }
  // A grid point whose value no frame can read - the renderer reads the grid trilinearly, one
  // grid spacing outside a surface, only at samples of non-zero opacity, which lie in bricks
  // that may be visible - holds the open sky (what it would hold with nothing near it), so
  // the projection runs only near the material (the thesis discards zero-opacity voxels).
  std::vector<float> openSky(std::size_t(out.coefficients), 0.f);
  for (std::size_t d = 0; d < directions.size(); ++d)
    for (int b = 0; b < out.coefficients; ++b) openSky[std::size_t(b)] += weight * basis[d * std::size_t(out.coefficients) + std::size_t(b)];
  auto mayBeRead = [&](const glm::vec3& p) {
    if (!bricks.classData) return true;
    glm::ivec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      const float reach = 2.f / out.volumeToSh[a] + 2.f; // two grid spacings and a voxel of gradient
      lo[a] = std::max(0, int(std::floor((p[a] - reach) / float(bricks.size))));
      hi[a] = int(std::floor((p[a] + reach) / float(bricks.size)));
    }
    hi = glm::min(hi, glm::ivec3(bricks.lastX, bricks.lastY, bricks.lastZ));
    for (int bk = lo.z; bk <= hi.z; ++bk)
      for (int bj = lo.y; bj <= hi.y; ++bj)
        for (int bi = lo.x; bi <= hi.x; ++bi)
          if (!bricks.emptyBrick({bi, bj, bk})) return true;
    return false;
  };
  // Profile (perf annotate, the same benchmark): the scalar march's time is spread over the
  // ~40 instructions of each step (no single stall); eight directions at a time in AVX2
  // lanes, with gathers for the cell bits, the corners and the optical-depth entries.
  VisibilityRays wide;
  bool useWide = false;
  if constexpr (std::is_same_v<T, float>) {
    useWide = cellBits && VisibilityRays::available() && volume.voxels.size() < (std::size_t(1) << 31);
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float)); // the directions as x, y, z floats
    if (useWide) {
      wide.voxels = volume.voxels.data();
      wide.nx = sampler.nx, wide.ny = sampler.ny, wide.nz = sampler.nz;
      wide.cellBits = cellBits;
      wide.directions = &indexDirections[0].x;
      wide.directionCount = int(indexDirections.size());
      wide.stepMiddles = stepMiddles.data();
      wide.stepLengths = stepLengthsF.data();
      wide.stepCount = int(stepMiddles.size());
      wide.stopDepth = stopDepth;
      wide.sigma = opticalDepth.entries().data();
      const TransferFunctionTable::View& v = opticalDepth.view();
      wide.lo = v.lo, wide.scale = v.scale, wide.last = v.last, wide.lastLow = v.lastLow, wide.next = v.next;
    }
  }
  // Rows of eight grid points that lie on voxels (the grid spacing along x a whole number
  // of voxels, 1..4; 4 at the default sh_scale 0.25) march together without gathers.
  const int spacing = int(std::lround(1.0 / double(out.volumeToSh.x)));
  std::optional<RowRays> rows;
  if (useWide && wide.next == 1 && wide.nx > 1 && RowRays::available(spacing)) rows.emplace(wide, spacing);
  const std::size_t directionCount = directions.size();
  auto project = [&](float* c, const float* depth) {
    projectVisibility(depth, int(directionCount), basis.data(), out.coefficients, weight, c);
  };
  tbb::parallel_for(0, out.size[2], [&](int k) {
    std::vector<float> depths(8 * directionCount);
    if (progress.cancelRequested()) return;
    for (int j = 0; j < out.size[1]; ++j) {
      if (progress.cancelRequested()) return; // a row of grid points: milliseconds, a slice: seconds
      for (int i0 = 0; i0 < out.size[0]; i0 += 8) {
        unsigned rowLanes = 0;
        glm::vec3 p0(0.f);
        for (int i = i0; i < std::min(i0 + 8, out.size[0]); ++i) {
          const glm::vec3 p = glm::vec3(float(i), float(j), float(k)) / out.volumeToSh;
          float* c = &out.values[gridIndex(out.size, i, j, k) * std::size_t(out.coefficients)];
          if (!mayBeRead(p)) {
            std::copy(openSky.begin(), openSky.end(), c);
            continue;
          }
          if (rows && p.x == float(spacing * i) && p.y == std::floor(p.y) && p.z == std::floor(p.z) && p.x <= float(rows->lastStart(0)) &&
              p.y <= float(rows->lastStart(1)) && p.z <= float(rows->lastStart(2))) {
            rowLanes |= 1u << (i - i0);
            p0 = glm::vec3(float(spacing * i0), p.y, p.z);
            continue;
          }
          if (useWide) {
            wide.march(p.x, p.y, p.z, depths.data());
            project(c, depths.data());
            continue;
          }
          for (std::size_t d = 0; d < directionCount; ++d) {
            float depth = 0.f;
            const glm::vec3 direction = indexDirections[d];
            for (std::size_t n = 0; n < stepMiddles.size() && depth < stopDepth; ++n) {
              const glm::vec3 q = p + direction * stepMiddles[n];
              if (q.x < 0.f || q.y < 0.f || q.z < 0.f || q.x > boxHi.x || q.y > boxHi.y || q.z > boxHi.z) break; // left the volume
              if (cellBits) {
                // Inside the box the cell index needs no clamping and is the same as trilinear's.
                const auto cell = sampler.cellIndexInside(q);
                if (!CellOccupancy::visible(cellBits, cell.base)) continue; // zero opacity: adds 0
                depth += opticalDepth.perMm(sampler.trilinearAt(sampler.cellAt(cell, q))) * stepLengthsF[n];
                continue;
              }
              if (bricks.empty(q)) continue;
              depth += opticalDepth.perMm(sampler.trilinear(q)) * stepLengthsF[n];
            }
            const float v = std::exp(-depth) * weight;
            for (int b = 0; b < out.coefficients; ++b) c[b] += v * basis[d * std::size_t(out.coefficients) + std::size_t(b)];
          }
        }
        if (!rowLanes) continue;
        rows->march(int(p0.x), int(p0.y), int(p0.z), rowLanes, depths.data());
        for (int l = 0; l < 8; ++l)
          if ((rowLanes >> l) & 1u)
            project(&out.values[gridIndex(out.size, i0 + l, j, k) * std::size_t(out.coefficients)], &depths[std::size_t(l) * directionCount]);
      }
    }
  });
  if (progress.cancelRequested()) throw Cancelled();
  return out;
}

float ShVolume::dot(const glm::vec3& volumeIndex, const float* light) const {
  return trilinearGrid(size, volumeIndex * volumeToSh, [&](int i, int j, int k) {
    const float* v = &values[gridIndex(size, i, j, k) * std::size_t(coefficients)];
    float sum = 0.f;
    for (int n = 0; n < coefficients; ++n) sum += v[n] * light[n];
    return sum;
  });
}

std::array<float, sh::kCoefficients> shLightCoefficients(const glm::dvec3& toLight, const SphericalHarmonicsSettings& s, double ambient) {
  glm::dvec3 u, v;
  perpendicularBasis(toLight, u, v);
  const sh::Rotation rotation(glm::dmat3(u, v, toLight)); // +z to the light
  const sh::Coefficients disk = rotation.apply(sh::diskLight(glm::radians(s.lightRadiusDeg)));
  const sh::Coefficients uniform = sh::uniformLight();
  std::array<float, sh::kCoefficients> out{};
  for (int i = 0; i < sh::kCoefficients; ++i)
    out[std::size_t(i)] = float((1.0 - ambient) * disk[std::size_t(i)] + ambient * uniform[std::size_t(i)]);
  return out;
}

#define TV_INSTANTIATE(T)                                                                                               \
  template ShVolume ShVolume::build<T>(const Image<T>&, const TransferFunctionTable&, const BrickLookup&,                 \
                                       const SphericalHarmonicsSettings&, ProgressReporter&, const CellOccupancy*);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

} // namespace tv
