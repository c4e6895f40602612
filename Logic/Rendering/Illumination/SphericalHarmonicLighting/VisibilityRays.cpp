#include "Rendering/Illumination/SphericalHarmonicLighting/VisibilityRays.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tv {

bool VisibilityRays::available() {
#if defined(__x86_64__) && defined(__GNUC__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) static void marchAvx2(const VisibilityRays& r, float px, float py, float pz, float* depthOut) {
  const __m256 zero = _mm256_setzero_ps();
  const __m256 hiX = _mm256_set1_ps(float(r.nx - 1)), hiY = _mm256_set1_ps(float(r.ny - 1)), hiZ = _mm256_set1_ps(float(r.nz - 1));
  const __m256i lastX = _mm256_set1_epi32(std::max(r.nx - 2, 0)), lastY = _mm256_set1_epi32(std::max(r.ny - 2, 0)),
                lastZ = _mm256_set1_epi32(std::max(r.nz - 2, 0));
  const int dx = r.nx > 1 ? 1 : 0, dy = r.ny > 1 ? r.nx : 0, dz = r.nz > 1 ? r.nx * r.ny : 0;
  const __m256i strideY = _mm256_set1_epi32(r.nx), strideZ = _mm256_set1_epi32(r.nx * r.ny);
  const __m256i vdx = _mm256_set1_epi32(dx), vdy = _mm256_set1_epi32(dy), vdz = _mm256_set1_epi32(dz);
  const __m256 lo = _mm256_set1_ps(r.lo), scale = _mm256_set1_ps(r.scale), last = _mm256_set1_ps(r.last), one = _mm256_set1_ps(1.f);
  const __m256i lastLow = _mm256_set1_epi32(r.lastLow), next = _mm256_set1_epi32(r.next), low5 = _mm256_set1_epi32(31),
                bitOne = _mm256_set1_epi32(1);
  const __m256 stop = _mm256_set1_ps(r.stopDepth);
  const int* bits32 = reinterpret_cast<const int*>(r.cellBits); // little endian: bit b of the 64-bit words is bit b % 32 of word b / 32
  for (int d0 = 0; d0 < r.directionCount; d0 += 8) {
    alignas(32) float x[8] = {}, y[8] = {}, z[8] = {};
    alignas(32) int lanes[8] = {};
    for (int l = 0; l < 8 && d0 + l < r.directionCount; ++l) {
      x[l] = r.directions[3 * (d0 + l)];
      y[l] = r.directions[3 * (d0 + l) + 1];
      z[l] = r.directions[3 * (d0 + l) + 2];
      lanes[l] = -1;
    }
    const __m256 dirX = _mm256_load_ps(x), dirY = _mm256_load_ps(y), dirZ = _mm256_load_ps(z);
    // `live`: the lanes still inside the volume (a comparison chain, no loads) picks what the
    // gathers read; `running` (depth below the stop) only masks the sums. The gathers of a
    // step then wait on no earlier step's loads, and steps overlap.
    __m256 live = _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(lanes)));
    __m256 running = live;
    __m256 depth = zero;
    const __m256 pX = _mm256_set1_ps(px), pY = _mm256_set1_ps(py), pZ = _mm256_set1_ps(pz);
    for (int n = 0; n < r.stepCount; ++n) {
      if (_mm256_movemask_ps(_mm256_and_ps(live, running)) == 0) break;
      const __m256 t = _mm256_set1_ps(r.stepMiddles[n]);
      // q = p + direction * middle, rounded as the scalar march (no fused multiply-add)
      const __m256 qx = _mm256_add_ps(pX, _mm256_mul_ps(dirX, t)), qy = _mm256_add_ps(pY, _mm256_mul_ps(dirY, t)),
                   qz = _mm256_add_ps(pZ, _mm256_mul_ps(dirZ, t));
      const __m256 inside = _mm256_and_ps(
          _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(qx, zero, _CMP_GE_OQ), _mm256_cmp_ps(qy, zero, _CMP_GE_OQ)),
                        _mm256_and_ps(_mm256_cmp_ps(qz, zero, _CMP_GE_OQ), _mm256_cmp_ps(qx, hiX, _CMP_LE_OQ))),
          _mm256_and_ps(_mm256_cmp_ps(qy, hiY, _CMP_LE_OQ), _mm256_cmp_ps(qz, hiZ, _CMP_LE_OQ)));
      live = _mm256_and_ps(live, inside); // a ray that left the volume stops
      // Cell index: truncation, clamped to the last cell (inactive lanes clamped into the grid too).
      const __m256i ix = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qx), lastX));
      const __m256i iy = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qy), lastY));
      const __m256i iz = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qz), lastZ));
      const __m256i base = _mm256_add_epi32(ix, _mm256_add_epi32(_mm256_mullo_epi32(iy, strideY), _mm256_mullo_epi32(iz, strideZ)));
      const __m256i words =
          _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), bits32, _mm256_srli_epi32(base, 5), _mm256_castps_si256(live), 4);
      const __m256i bit = _mm256_and_si256(_mm256_srlv_epi32(words, _mm256_and_si256(base, low5)), bitOne);
      const __m256 occupied = _mm256_and_ps(live, _mm256_castsi256_ps(_mm256_cmpeq_epi32(bit, bitOne)));
      if (_mm256_movemask_ps(occupied) == 0) continue;
#define TV_CORNER(offset) _mm256_mask_i32gather_ps(zero, r.voxels, _mm256_add_epi32(base, offset), occupied, 4)
      const __m256 fx = _mm256_sub_ps(qx, _mm256_cvtepi32_ps(ix)), fy = _mm256_sub_ps(qy, _mm256_cvtepi32_ps(iy)),
                   fz = _mm256_sub_ps(qz, _mm256_cvtepi32_ps(iz));
      const __m256 gx = _mm256_sub_ps(one, fx), gy = _mm256_sub_ps(one, fy), gz = _mm256_sub_ps(one, fz);
      const __m256i dxy = _mm256_add_epi32(vdx, vdy), dxz = _mm256_add_epi32(vdx, vdz), dyz = _mm256_add_epi32(vdy, vdz),
                    dxyz = _mm256_add_epi32(dxy, vdz);
      const __m256 c00 = _mm256_fmadd_ps(TV_CORNER(vdx), fx, _mm256_mul_ps(TV_CORNER(_mm256_setzero_si256()), gx));
      const __m256 c10 = _mm256_fmadd_ps(TV_CORNER(dxy), fx, _mm256_mul_ps(TV_CORNER(vdy), gx));
      const __m256 c01 = _mm256_fmadd_ps(TV_CORNER(dxz), fx, _mm256_mul_ps(TV_CORNER(vdz), gx));
      const __m256 c11 = _mm256_fmadd_ps(TV_CORNER(dxyz), fx, _mm256_mul_ps(TV_CORNER(dyz), gx));
      const __m256 value = _mm256_fmadd_ps(_mm256_fmadd_ps(c01, gy, _mm256_mul_ps(c11, fy)), fz,
                                           _mm256_mul_ps(_mm256_fmadd_ps(c00, gy, _mm256_mul_ps(c10, fy)), gz));
#undef TV_CORNER
      // Optical depth per mm: OpticalDepthTable::perMm.
      const __m256 position = _mm256_min_ps(last, _mm256_max_ps(zero, _mm256_mul_ps(_mm256_sub_ps(value, lo), scale)));
      const __m256i entry = _mm256_min_epi32(_mm256_cvttps_epi32(position), lastLow);
      const __m256 f = _mm256_sub_ps(position, _mm256_cvtepi32_ps(entry));
      const __m256 s0 = _mm256_mask_i32gather_ps(zero, r.sigma, entry, occupied, 4);
      const __m256 s1 = _mm256_mask_i32gather_ps(zero, r.sigma, _mm256_add_epi32(entry, next), occupied, 4);
      const __m256 sigma = _mm256_fmadd_ps(s1, f, _mm256_mul_ps(s0, _mm256_sub_ps(one, f)));
      depth = _mm256_add_ps(depth, _mm256_and_ps(_mm256_and_ps(occupied, running), _mm256_mul_ps(sigma, _mm256_set1_ps(r.stepLengths[n]))));
      running = _mm256_and_ps(running, _mm256_cmp_ps(depth, stop, _CMP_LT_OQ));
    }
    alignas(32) float out[8];
    _mm256_store_ps(out, depth);
    for (int l = 0; l < 8 && d0 + l < r.directionCount; ++l) depthOut[d0 + l] = out[l];
  }
}

// The same march with AVX-512 (VL, DQ): each corner pair along x, (v[c], v[c + 1]), is one
// 64-bit element of a 512-bit gather, and so is the optical-depth pair (sigma[e], sigma[e + 1]):
// 1 + 4 + 1 gathers of 8 elements a step instead of 1 + 8 + 2, with the same values and the
// same arithmetic (the sums equal the AVX2 kernel's bit for bit). Needs nx > 1.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized" // GCC 12: _mm512_undefined inside the AVX-512 conversions
__attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq"))) static void marchAvx512(const VisibilityRays& r, float px, float py,
                                                                                         float pz, float* depthOut) {
  const __m256 zero = _mm256_setzero_ps();
  const __m256 hiX = _mm256_set1_ps(float(r.nx - 1)), hiY = _mm256_set1_ps(float(r.ny - 1)), hiZ = _mm256_set1_ps(float(r.nz - 1));
  const __m256i lastX = _mm256_set1_epi32(std::max(r.nx - 2, 0)), lastY = _mm256_set1_epi32(std::max(r.ny - 2, 0)),
                lastZ = _mm256_set1_epi32(std::max(r.nz - 2, 0));
  const int dy = r.ny > 1 ? r.nx : 0, dz = r.nz > 1 ? r.nx * r.ny : 0;
  const __m256i strideY = _mm256_set1_epi32(r.nx), strideZ = _mm256_set1_epi32(r.nx * r.ny);
  const __m256i vdy = _mm256_set1_epi32(dy), vdz = _mm256_set1_epi32(dz), vdyz = _mm256_set1_epi32(dy + dz);
  const __m256 lo = _mm256_set1_ps(r.lo), scale = _mm256_set1_ps(r.scale), last = _mm256_set1_ps(r.last), one = _mm256_set1_ps(1.f);
  const __m256i lastLow = _mm256_set1_epi32(r.lastLow), low5 = _mm256_set1_epi32(31), bitOne = _mm256_set1_epi32(1);
  const __m256 stop = _mm256_set1_ps(r.stopDepth);
  const int* bits32 = reinterpret_cast<const int*>(r.cellBits);
  const __m256 pX = _mm256_set1_ps(px), pY = _mm256_set1_ps(py), pZ = _mm256_set1_ps(pz);
#define TV_LOW(pairs) _mm256_castsi256_ps(_mm512_cvtepi64_epi32(_mm512_castpd_si512(pairs)))
#define TV_HIGH(pairs) _mm256_castsi256_ps(_mm512_cvtepi64_epi32(_mm512_srli_epi64(_mm512_castpd_si512(pairs), 32)))
  for (int d0 = 0; d0 < r.directionCount; d0 += 8) {
    const int count = std::min(8, r.directionCount - d0);
    alignas(32) float x[8] = {}, y[8] = {}, z[8] = {};
    for (int l = 0; l < count; ++l) {
      x[l] = r.directions[3 * (d0 + l)];
      y[l] = r.directions[3 * (d0 + l) + 1];
      z[l] = r.directions[3 * (d0 + l) + 2];
    }
    const __m256 dirX = _mm256_load_ps(x), dirY = _mm256_load_ps(y), dirZ = _mm256_load_ps(z);
    // `live`: inside the volume (loads never wait on an earlier step's sums); `running`: below the stop.
    __mmask8 live = __mmask8((1u << count) - 1), running = live;
    __m256 depth = zero;
    for (int n = 0; n < r.stepCount; ++n) {
      if ((live & running) == 0) break;
      const __m256 t = _mm256_set1_ps(r.stepMiddles[n]);
      const __m256 qx = _mm256_add_ps(pX, _mm256_mul_ps(dirX, t)), qy = _mm256_add_ps(pY, _mm256_mul_ps(dirY, t)),
                   qz = _mm256_add_ps(pZ, _mm256_mul_ps(dirZ, t));
      __mmask8 inside = _mm256_mask_cmp_ps_mask(live, qx, zero, _CMP_GE_OQ);
      inside = _mm256_mask_cmp_ps_mask(inside, qy, zero, _CMP_GE_OQ);
      inside = _mm256_mask_cmp_ps_mask(inside, qz, zero, _CMP_GE_OQ);
      inside = _mm256_mask_cmp_ps_mask(inside, qx, hiX, _CMP_LE_OQ);
      inside = _mm256_mask_cmp_ps_mask(inside, qy, hiY, _CMP_LE_OQ);
      live = _mm256_mask_cmp_ps_mask(inside, qz, hiZ, _CMP_LE_OQ);
      const __m256i ix = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qx), lastX));
      const __m256i iy = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qy), lastY));
      const __m256i iz = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qz), lastZ));
      const __m256i base = _mm256_add_epi32(ix, _mm256_add_epi32(_mm256_mullo_epi32(iy, strideY), _mm256_mullo_epi32(iz, strideZ)));
      const __m256i words = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), live, _mm256_srli_epi32(base, 5), bits32, 4);
      const __mmask8 occupied =
          _mm256_mask_test_epi32_mask(live, _mm256_srlv_epi32(words, _mm256_and_si256(base, low5)), bitOne);
      const __m512d r00 = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, base, r.voxels, 4);
      const __m512d r10 = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, _mm256_add_epi32(base, vdy), r.voxels, 4);
      const __m512d r01 = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, _mm256_add_epi32(base, vdz), r.voxels, 4);
      const __m512d r11 = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, _mm256_add_epi32(base, vdyz), r.voxels, 4);
      const __m256 fx = _mm256_sub_ps(qx, _mm256_cvtepi32_ps(ix)), fy = _mm256_sub_ps(qy, _mm256_cvtepi32_ps(iy)),
                   fz = _mm256_sub_ps(qz, _mm256_cvtepi32_ps(iz));
      const __m256 gx = _mm256_sub_ps(one, fx), gy = _mm256_sub_ps(one, fy), gz = _mm256_sub_ps(one, fz);
      const __m256 c00 = _mm256_fmadd_ps(TV_HIGH(r00), fx, _mm256_mul_ps(TV_LOW(r00), gx));
      const __m256 c10 = _mm256_fmadd_ps(TV_HIGH(r10), fx, _mm256_mul_ps(TV_LOW(r10), gx));
      const __m256 c01 = _mm256_fmadd_ps(TV_HIGH(r01), fx, _mm256_mul_ps(TV_LOW(r01), gx));
      const __m256 c11 = _mm256_fmadd_ps(TV_HIGH(r11), fx, _mm256_mul_ps(TV_LOW(r11), gx));
      const __m256 value = _mm256_fmadd_ps(_mm256_fmadd_ps(c01, gy, _mm256_mul_ps(c11, fy)), fz,
                                           _mm256_mul_ps(_mm256_fmadd_ps(c00, gy, _mm256_mul_ps(c10, fy)), gz));
      const __m256 position = _mm256_min_ps(last, _mm256_max_ps(zero, _mm256_mul_ps(_mm256_sub_ps(value, lo), scale)));
      const __m256i entry = _mm256_min_epi32(_mm256_cvttps_epi32(position), lastLow);
      const __m256 f = _mm256_sub_ps(position, _mm256_cvtepi32_ps(entry));
      const __m512d s = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, entry, r.sigma, 4); // sigma[e], sigma[e + 1]
      const __m256 sigma = _mm256_fmadd_ps(TV_HIGH(s), f, _mm256_mul_ps(TV_LOW(s), _mm256_sub_ps(one, f)));
      depth = _mm256_mask_add_ps(depth, occupied & running, depth, _mm256_mul_ps(sigma, _mm256_set1_ps(r.stepLengths[n])));
      running = _mm256_mask_cmp_ps_mask(running, depth, stop, _CMP_LT_OQ);
    }
    alignas(32) float out[8];
    _mm256_store_ps(out, depth);
    for (int l = 0; l < count; ++l) depthOut[d0 + l] = out[l];
  }
#undef TV_LOW
#undef TV_HIGH
}
#pragma GCC diagnostic pop

bool VisibilityRays::wideAvailable() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  return yes;
}
#else
bool VisibilityRays::wideAvailable() { return false; }
#endif

void VisibilityRays::march(float px, float py, float pz, float* depth) const {
#if defined(__x86_64__) && defined(__GNUC__)
  if (pairGathers && nx > 1 && next == 1 && wideAvailable())
    marchAvx512(*this, px, py, pz, depth);
  else
    marchAvx2(*this, px, py, pz, depth);
#endif
}

RowRays::RowRays(const VisibilityRays& rays, int spacing) : r_(rays), spacing_(spacing) {
  const int n[3] = {r_.nx, r_.ny, r_.nz};
  for (int a = 0; a < 3; ++a) {
    bool parallel = false;
    for (int d = 0; d < r_.directionCount; ++d) parallel = parallel || r_.directions[3 * d + a] == 0.f;
    lastStart_[a] = parallel ? n[a] - 2 : n[a] - 1;
  }
  const std::int64_t stride[3] = {1, r_.nx, std::int64_t(r_.nx) * r_.ny};
  steps_.resize(std::size_t(r_.directionCount) * std::size_t(r_.stepCount));
  inside_.resize(std::size_t(r_.directionCount) * std::size_t(n[0] + n[1] + n[2]));
  for (int d = 0; d < r_.directionCount; ++d) {
    const float* w = r_.directions + 3 * d;
    for (int s = 0; s < r_.stepCount; ++s) {
      std::int64_t offset = 0;
      float f[3];
      for (int a = 0; a < 3; ++a) {
        const float o = w[a] * r_.stepMiddles[s]; // the march's direction * middle
        const float cell = std::floor(o);
        offset += std::int64_t(cell) * stride[a];
        f[a] = o - cell;
      }
      steps_[std::size_t(d) * std::size_t(r_.stepCount) + std::size_t(s)] = {std::int32_t(offset), f[0], f[1], f[2], r_.stepLengths[s]};
    }
    // Per axis and start coordinate p: the steps before the ray leaves [0, n - 1] (the march's
    // test on p + o) or its cell's lowest corner leaves [0, n - 2] (a sample exactly on the far
    // face, which the march clamps into the last cell: there the ray stops one step early).
    std::uint16_t* out = &inside_[std::size_t(d) * std::size_t(n[0] + n[1] + n[2])];
    for (int a = 0; a < 3; ++a)
      for (int p = 0; p < n[a]; ++p) {
        int s = 0;
        for (; s < r_.stepCount; ++s) {
          const float o = w[a] * r_.stepMiddles[s];
          const float q = float(p) + o, cell = float(p) + std::floor(o);
          if (q < 0.f || q > float(n[a] - 1) || cell < 0.f || cell > float(n[a] - 2)) break;
        }
        *out++ = std::uint16_t(s);
      }
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
bool RowRays::available(int spacing) {
  static const bool yes = VisibilityRays::available() && VisibilityRays::wideAvailable() && __builtin_cpu_supports("bmi2");
  return yes && spacing >= 1 && spacing <= 4;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized" // GCC 12: _mm512_undefined inside the AVX-512 conversions
__attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq,bmi2"))) void RowRays::march(int i, int j, int k, unsigned lanes,
                                                                                          float* depthOut) const {
  const int m = spacing_;
  const std::int64_t dy = r_.nx, dz = std::int64_t(r_.nx) * r_.ny, total = dz * r_.nz;
  const std::int64_t base = i + dy * j + dz * k;
  const std::int64_t rows[4] = {0, dy, dz, dy + dz}; // the corner rows: (y, z), (y + 1, z), (y, z + 1), (y + 1, z + 1)
  // Lane l's corner pair (x, x + 1) sits at m l and m l + 1 of the 32 floats from the lane-0 cell.
  alignas(64) int pick[16];
  for (int l = 0; l < 8; ++l) pick[l] = m * l, pick[8 + l] = m * l + 1;
  const __m512i pickPairs = _mm512_load_si512(pick);
  std::uint64_t laneBits = 0; // bits 0, m, 2m, ... of a cell-bit word
  for (int l = 0; l < 8; ++l) laneBits |= std::uint64_t(1) << (m * l);
  const std::uint64_t wordCount = std::uint64_t((total + 63) / 64);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.f);
  const __m256 lo = _mm256_set1_ps(r_.lo), scale = _mm256_set1_ps(r_.scale), last = _mm256_set1_ps(r_.last);
  const __m256i lastLow = _mm256_set1_epi32(r_.lastLow);
  const __m256 stop = _mm256_set1_ps(r_.stopDepth);
  const std::size_t axes = std::size_t(r_.nx + r_.ny + r_.nz);
  alignas(32) int exits[8];
  for (int d = 0; d < r_.directionCount; ++d) {
    const std::uint16_t* in = &inside_[std::size_t(d) * axes];
    const int countYz = std::min(int(in[r_.nx + j]), int(in[r_.nx + r_.ny + k]));
    int count = 0;
    for (int l = 0; l < 8; ++l) {
      exits[l] = (lanes >> l) & 1u ? std::min(countYz, int(in[i + m * l])) : 0;
      count = std::max(count, exits[l]);
    }
    const __m256i exit = _mm256_load_si256(reinterpret_cast<const __m256i*>(exits));
    const Step* step = &steps_[std::size_t(d) * std::size_t(r_.stepCount)];
    // `live` (inside the volume) picks what is read and never waits on a sum; `running`
    // (below the stop) masks the sums only, so the loads of a step overlap earlier steps.
    __mmask8 running = __mmask8(lanes);
    __m256 depth = zero;
    for (int s = 0; s < count; ++s) {
      const __mmask8 live = _mm256_mask_cmpgt_epi32_mask(__mmask8(lanes), exit, _mm256_set1_epi32(s));
      if ((live & running) == 0) break;
      const std::int64_t c = base + step[s].offset; // lane 0's cell (lane 0 itself may be outside)
      // The eight lanes' cell bits: bits c, c + m, ... of the bit array, from two words.
      std::uint64_t word;
      if (c >= 0 && std::uint64_t(c >> 6) + 1 < wordCount) {
        const unsigned shift = unsigned(c & 63);
        const std::uint64_t w0 = r_.cellBits[c >> 6], w1 = r_.cellBits[(c >> 6) + 1];
        word = shift ? (w0 >> shift) | (w1 << (64 - shift)) : w0;
      } else { // the first or last words of the volume: bit by bit
        word = 0;
        for (int l = 0; l < 8; ++l) {
          const std::int64_t cl = c + m * l;
          if ((live >> l) & 1) word |= ((r_.cellBits[cl >> 6] >> (cl & 63)) & 1u) << (m * l);
        }
      }
      const __mmask8 occupied = __mmask8(live & _pext_u64(word, laneBits));
      if (occupied == 0) continue;
      const __m256 fx = _mm256_set1_ps(step[s].fx), fy = _mm256_set1_ps(step[s].fy), fz = _mm256_set1_ps(step[s].fz);
      const __m256 gx = _mm256_sub_ps(one, fx), gy = _mm256_sub_ps(one, fy), gz = _mm256_sub_ps(one, fz);
      __m256 corner[4];
#pragma GCC unroll 4
      for (int q = 0; q < 4; ++q) {
        const std::int64_t a = c + rows[q];
        __m512 first, second;
        if (a >= 0 && a + 32 <= total) {
          first = _mm512_loadu_ps(r_.voxels + a);
          second = _mm512_loadu_ps(r_.voxels + a + 16);
        } else { // masked loads: nothing outside the volume is read
          auto mask = [&](std::int64_t from) {
            unsigned bits = 0;
            for (int e = 0; e < 16; ++e) bits |= unsigned(from + e >= 0 && from + e < total) << e;
            return __mmask16(bits);
          };
          first = _mm512_maskz_loadu_ps(mask(a), r_.voxels + a);
          second = _mm512_maskz_loadu_ps(mask(a + 16), r_.voxels + a + 16);
        }
        const __m512 pairs = _mm512_permutex2var_ps(first, pickPairs, second); // 8 lows, then 8 highs
        const __m256 low = _mm512_castps512_ps256(pairs), high = _mm512_extractf32x8_ps(pairs, 1);
        corner[q] = _mm256_fmadd_ps(high, fx, _mm256_mul_ps(low, gx)); // the AVX2 march's blend
      }
      const __m256 value = _mm256_fmadd_ps(_mm256_fmadd_ps(corner[2], gy, _mm256_mul_ps(corner[3], fy)), fz,
                                           _mm256_mul_ps(_mm256_fmadd_ps(corner[0], gy, _mm256_mul_ps(corner[1], fy)), gz));
      const __m256 position = _mm256_min_ps(last, _mm256_max_ps(zero, _mm256_mul_ps(_mm256_sub_ps(value, lo), scale)));
      const __m256i entry = _mm256_min_epi32(_mm256_cvttps_epi32(position), lastLow);
      const __m256 f = _mm256_sub_ps(position, _mm256_cvtepi32_ps(entry));
      const __m512d sigmaPairs = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), occupied, entry, r_.sigma, 4);
      const __m512i sp = _mm512_castpd_si512(sigmaPairs);
      const __m256 s0 = _mm256_castsi256_ps(_mm512_cvtepi64_epi32(sp)), s1 = _mm256_castsi256_ps(_mm512_cvtepi64_epi32(_mm512_srli_epi64(sp, 32)));
      const __m256 sigma = _mm256_fmadd_ps(s1, f, _mm256_mul_ps(s0, _mm256_sub_ps(one, f)));
      depth = _mm256_mask_add_ps(depth, occupied & running, depth, _mm256_mul_ps(sigma, _mm256_set1_ps(step[s].length)));
      running = _mm256_mask_cmp_ps_mask(running, depth, stop, _CMP_LT_OQ);
    }
    alignas(32) float out[8];
    _mm256_store_ps(out, depth);
    for (int l = 0; l < 8; ++l)
      if ((lanes >> l) & 1u) depthOut[std::size_t(l) * std::size_t(r_.directionCount) + std::size_t(d)] = out[l];
  }
}
#pragma GCC diagnostic pop
#else
bool RowRays::available(int) { return false; }
void RowRays::march(int, int, int, unsigned, float*) const {}
#endif

static void projectScalar(const float* depth, int directionCount, const float* basis, int coefficients, float weight, float* c) {
  for (int d = 0; d < directionCount; ++d) {
    const float v = std::exp(-depth[d]) * weight;
    for (int b = 0; b < coefficients; ++b) c[b] += v * basis[d * coefficients + b];
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized" // GCC 12: _mm512_undefined inside the AVX-512 intrinsics
__attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq"))) static void projectAvx512(const float* depth, int directionCount,
                                                                                          const float* basis, int coefficients,
                                                                                          float weight, float* c) {
  const __mmask16 rowMask = __mmask16((1u << coefficients) - 1u);
  __m512 sum = _mm512_maskz_loadu_ps(rowMask, c);
  alignas(64) float visible[16];
  for (int d0 = 0; d0 < directionCount; d0 += 16) {
    const int count = std::min(16, directionCount - d0);
    // exp(x), x = -depth clamped to [-87, 0]: x = n ln 2 + r, |r| <= ln 2 / 2, Cephes' expf polynomial, times 2^n.
    const __m512 x = _mm512_max_ps(_mm512_set1_ps(-87.f),
                                   _mm512_min_ps(_mm512_setzero_ps(), _mm512_sub_ps(_mm512_setzero_ps(),
                                                                                  _mm512_maskz_loadu_ps(__mmask16((1u << count) - 1u), depth + d0))));
    const __m512 n = _mm512_roundscale_ps(_mm512_mul_ps(x, _mm512_set1_ps(1.44269504088896341f)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    __m512 r = _mm512_fnmadd_ps(n, _mm512_set1_ps(0.693359375f), x);
    r = _mm512_fnmadd_ps(n, _mm512_set1_ps(-2.12194440e-4f), r);
    __m512 p = _mm512_set1_ps(1.9875691500E-4f);
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.3981999507E-3f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(8.3334519073E-3f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(4.1665795894E-2f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.6666665459E-1f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(5.0000001201E-1f));
    p = _mm512_fmadd_ps(p, _mm512_mul_ps(r, r), _mm512_add_ps(r, _mm512_set1_ps(1.f)));
    _mm512_store_ps(visible, _mm512_mul_ps(_mm512_scalef_ps(p, n), _mm512_set1_ps(weight)));
    for (int l = 0; l < count; ++l)
      sum = _mm512_fmadd_ps(_mm512_set1_ps(visible[l]), _mm512_maskz_loadu_ps(rowMask, basis + (d0 + l) * coefficients), sum);
  }
  _mm512_mask_storeu_ps(c, rowMask, sum);
}
#pragma GCC diagnostic pop
#endif

void projectVisibility(const float* depth, int directionCount, const float* basis, int coefficients, float weight, float* c) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (coefficients <= 16 && VisibilityRays::wideAvailable()) return projectAvx512(depth, directionCount, basis, coefficients, weight, c);
#endif
  projectScalar(depth, directionCount, basis, coefficients, weight, c);
}

} // namespace tv
