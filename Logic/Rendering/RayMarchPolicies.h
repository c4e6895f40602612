#pragma once
/// The shared policies of the ray-march core (RayMarch.h): classification of a scalar volume
/// by a transfer function table (with cell occupancy bits), the unshaded shading, and
/// front-to-back compositing with the surface and early-termination thresholds as knobs.
#include "Core/Inline.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Compositing.h"
#include "Rendering/RayMarch.h"
#include "Rendering/RayBox.h"
#include "Rendering/RenderResult.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/Shading/NormalShading.h"
#include "Rendering/TransferFunction.h"
#include "Rendering/VolumeSampler.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace tv {

/// How a classification reads the scalar: trilinear always (the fast instantiations), or as
/// the frame's interpolation says.
enum class Filtering { Trilinear, AsRequested };

/// A scalar sample classified by the TF table. Whole steps read opacity already corrected for
/// the step (`stepTable`); only a shortened last segment pays for the exact correction.
/// Cells whose occupancy bit is clear (zero opacity for certain) are neither interpolated nor
/// looked up, and not counted.
template <typename T, Filtering F>
struct TfClassification {
  struct Sample {
    GridCell cell;
    glm::vec3 rgb;
    float alpha;
  };
  VolumeSampler<T> sampler; ///< by value: its numbers stay in registers
  TransferFunctionTable::View stepTable, table;
  const std::uint64_t* cellBits = nullptr; ///< null: every cell is sampled
  bool trilinear = true;
  std::uint64_t samples = 0; ///< samples interpolated (the frame report's count)

  TfClassification(const VolumeSampler<T>& s, const TransferFunctionTable& step, const TransferFunctionTable& exact,
                   const CellOccupancy* cells, Interpolation interpolation)
      : sampler(s), stepTable(step), table(exact), cellBits(cells ? cells->bits.data() : nullptr),
        trilinear(interpolation == Interpolation::Trilinear) {}

  TV_INLINE bool operator()(const glm::vec3& q, double, double length, bool wholeStep, Sample& s) {
    const auto index = sampler.cellIndexInside(q);
    if (cellBits && !CellOccupancy::visible(cellBits, index.base)) return false; // air: zero opacity for certain
    s.cell = sampler.cellAt(index, q);
    const float value = F == Filtering::Trilinear || trilinear ? sampler.trilinearAt(s.cell) : sampler.nearestAt(s.cell);
    ++samples;
    glm::vec4 classified;
    if (wholeStep) {
      classified = stepTable.lookup(value);
      s.alpha = classified.a;
    } else {
      classified = table.lookup(value);
      s.alpha = correctedOpacity(classified.a, float(length));
    }
    s.rgb = glm::vec3(classified);
    return s.alpha > 0.f;
  }

  /// kMarchLanes whole steps at once (RayMarch.h's batches): positions, cell indices,
  /// occupancy, fractions, the trilinear scalar and the TF index in SIMD lanes (GCC vector
  /// extensions, SSE2 here; a GPU port runs one lane per invocation), the corner reads and the
  /// TF rows per lane. Every lane computes exactly what `operator()` computes for its sample
  /// (the same operations in the same order), so the image does not change. Then, in order,
  /// `each(sample, q, k)` for every sample with alpha > 0 until it returns true (the ray is
  /// done; samples after it are neither counted nor used).
  static constexpr bool lanes = F == Filtering::Trilinear && (std::is_integral_v<T> || std::is_same_v<T, float>) && sizeof(T) <= 4;
  /// Lane indices are 32-bit: volumes of fewer than 2^32 voxels (else one at a time).
  bool lanesApply() const { return std::size_t(sampler.nz) * sampler.strideZ < (std::size_t(1) << 32); }

  template <typename Each>
  TV_INLINE bool classifyLanes(const glm::vec3& first, const glm::vec3& stride, const std::int64_t* ks, int count, Each&& each) {
    typedef float F4 __attribute__((vector_size(16)));
    typedef std::int32_t I4 __attribute__((vector_size(16)));
    typedef std::uint32_t U4 __attribute__((vector_size(16)));
    static_assert(kMarchLanes == 4, "the lanes are SSE-wide");
    // A short last batch repeats its last sample in the unused lanes (computed, not used).
    const std::int64_t k3 = ks[count - 1];
    const I4 ki = {std::int32_t(ks[0]), std::int32_t(count > 1 ? ks[1] : k3), std::int32_t(count > 2 ? ks[2] : k3), std::int32_t(k3)};
    const F4 kf = __builtin_convertvector(ki, F4); // float(k) of the int64 k: the same rounding
    const F4 px = first.x + stride.x * kf, py = first.y + stride.y * kf, pz = first.z + stride.z * kf;
    // cellIndexInside: truncation, then an unsigned min with the last cell.
    auto index = [](const F4& v, int last) TV_INLINE_LAMBDA {
      const U4 u = U4(__builtin_convertvector(v, I4)), l = U4{} + std::uint32_t(last);
      return U4(l < u ? l : u);
    };
    const U4 ui = index(px, sampler.lastCellX), uj = index(py, sampler.lastCellY), uk = index(pz, sampler.lastCellZ);
    const U4 base = ui + std::uint32_t(sampler.strideY) * uj + std::uint32_t(sampler.strideZ) * uk;
    unsigned visible = (1u << count) - 1u;
    if (cellBits)
      for (int l = 0; l < count; ++l)
        if (!CellOccupancy::visible(cellBits, base[l])) visible &= ~(1u << l);
    if (!visible) return false;
    const F4 fx = px - __builtin_convertvector(I4(ui), F4), fy = py - __builtin_convertvector(I4(uj), F4),
             fz = pz - __builtin_convertvector(I4(uk), F4);
    // The 8 corners, as interpolateCell reads them.
    const std::size_t dx = sampler.cellDx, dy = sampler.cellDy, dz = sampler.cellDz;
    const std::size_t at[8] = {0, dx, dy, dy + dx, dz, dz + dx, dz + dy, dz + dy + dx};
    const T* c[4] = {sampler.voxels + base[0], sampler.voxels + base[1], sampler.voxels + base[2], sampler.voxels + base[3]};
    F4 v[8];
    for (int n = 0; n < 8; ++n) v[n] = F4{float(c[0][at[n]]), float(c[1][at[n]]), float(c[2][at[n]]), float(c[3][at[n]])};
    const F4 gx = 1.f - fx, gy = 1.f - fy, gz = 1.f - fz;
    const F4 c00 = v[0] * gx + v[1] * fx, c10 = v[2] * gx + v[3] * fx, c01 = v[4] * gx + v[5] * fx, c11 = v[6] * gx + v[7] * fx;
    const F4 value = (c00 * gy + c10 * fy) * gz + (c01 * gy + c11 * fy) * fz;
    // stepTable.lookup, its index in lanes: std::max(0, y) is (0 < y ? y : 0), std::min(last, m) is (m < last ? m : last).
    const F4 y = (value - stepTable.lo) * stepTable.scale;
    const F4 zero{};
    const F4 mx = zero < y ? y : zero;
    const F4 lastT = zero + stepTable.last;
    const F4 t = mx < lastT ? mx : lastT;
    const I4 ti = __builtin_convertvector(t, I4), lastLow = I4{} + stepTable.lastLow;
    const I4 ii = lastLow < ti ? lastLow : ti;
    const F4 f = t - __builtin_convertvector(ii, F4), g = 1.f - f;
    for (int l = 0; l < count; ++l) {
      if (!(visible >> l & 1u)) continue;
      ++samples;
      const TransferFunctionTable::View::Entry e = stepTable.entries[ii[l]] * g[l] + stepTable.entries[ii[l] + stepTable.next] * f[l];
      if (!(e[3] > 0.f)) continue;
      Sample s;
      s.alpha = e[3];
      s.rgb = glm::vec3(e[0], e[1], e[2]);
      s.cell.base = base[l];
      s.cell.dx = dx;
      s.cell.dy = dy;
      s.cell.dz = dz;
      s.cell.fx = fx[l];
      s.cell.fy = fy[l];
      s.cell.fz = fz[l];
      if (each(s, glm::vec3(px[l], py[l], pz[l]), ks[l])) return true;
    }
    return false;
  }
};

/// The classified colour as it is.
struct Unshaded {
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3&) const {
    return s.rgb;
  }
};

/// Blinn-Phong from the frame's table of shaded normal codes and the cached normal volume
/// (Shading/NormalShading.h): a sample blends its 8 corners' shades, one view direction per
/// frame. `Sample` must carry the cell of its scalar (TfClassification does).
struct NormalTableShading {
  const ShadingTable* shading;
  const std::uint16_t* codes; ///< NormalVolume::codes
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3&) const {
    const std::uint16_t* corner = codes + s.cell.base;
    return shading->shade(s.rgb, s.cell, [corner](std::size_t offset) { return corner[offset]; }, glm::vec3(1.f));
  }
};

/// Blinn-Phong per sample on the opacity gradient (cached gradient volume, or six classified
/// samples when none is), for one ray's view direction.
template <typename T>
struct GradientBlinnPhong {
  const VolumeSampler<T>& sampler;
  const TransferFunctionTable& table;
  const GradientVolume* gradients; ///< null: gradients on the fly
  glm::mat3 indexGradientToWorld;
  glm::vec3 toEye;
  const std::vector<ShadingLight>& lights;
  const BlinnPhongSettings& phong;
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    const glm::vec3 g = gradients ? gradients->trilinearAt(s.cell) : opacityGradient(sampler, table, q, Interpolation::Trilinear);
    return shadeBlinnPhong(s.rgb, indexGradientToWorld * g, toEye, lights, phong);
  }
};

/// Front to back (eq. 2.9): records the depth and world point of the sample at which the
/// accumulated opacity first reaches `surface`, and ends the ray at `termination`.
struct FrontToBack {
  const Ray* ray = nullptr; ///< world ray, for the first-hit point
  float surface = 0.5f, termination = 0.99f;
  glm::vec4 color{0.f};
  float depth = RenderResult::noDepth();
  glm::vec3 hit{0.f};

  FrontToBack(const Ray& r, float surfaceOpacity, float terminationOpacity)
      : ray(&r), surface(surfaceOpacity), termination(terminationOpacity) {}

  template <typename Sample>
  TV_INLINE bool operator()(const glm::vec3& rgb, const Sample& s, double t, double length) {
    const float before = color.a;
    // compositeFrontToBack 4-wide: the same operations per channel (alpha: weight x 1).
    typedef float Rgba __attribute__((vector_size(16)));
    Rgba c;
    std::memcpy(&c, &color, sizeof c);
    const float weight = (1.f - before) * s.alpha;
    c += weight * Rgba{rgb.r, rgb.g, rgb.b, 1.f};
    std::memcpy(&color, &c, sizeof c);
    if (before < surface && color.a >= surface) {
      depth = float(t + 0.5 * length);
      hit = glm::vec3(ray->origin + ray->direction * (t + 0.5 * length));
    }
    return color.a >= termination;
  }
};

} // namespace tv
