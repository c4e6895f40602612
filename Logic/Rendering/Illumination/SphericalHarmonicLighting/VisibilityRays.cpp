#include "Rendering/Illumination/SphericalHarmonicLighting/VisibilityRays.h"

#include <immintrin.h>

#include <algorithm>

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
    __m256 active = _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(lanes)));
    __m256 depth = zero;
    const __m256 pX = _mm256_set1_ps(px), pY = _mm256_set1_ps(py), pZ = _mm256_set1_ps(pz);
    for (int n = 0; n < r.stepCount; ++n) {
      if (_mm256_movemask_ps(active) == 0) break;
      const __m256 t = _mm256_set1_ps(r.stepMiddles[n]);
      // q = p + direction * middle, rounded as the scalar march (no fused multiply-add)
      const __m256 qx = _mm256_add_ps(pX, _mm256_mul_ps(dirX, t)), qy = _mm256_add_ps(pY, _mm256_mul_ps(dirY, t)),
                   qz = _mm256_add_ps(pZ, _mm256_mul_ps(dirZ, t));
      const __m256 inside = _mm256_and_ps(
          _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(qx, zero, _CMP_GE_OQ), _mm256_cmp_ps(qy, zero, _CMP_GE_OQ)),
                        _mm256_and_ps(_mm256_cmp_ps(qz, zero, _CMP_GE_OQ), _mm256_cmp_ps(qx, hiX, _CMP_LE_OQ))),
          _mm256_and_ps(_mm256_cmp_ps(qy, hiY, _CMP_LE_OQ), _mm256_cmp_ps(qz, hiZ, _CMP_LE_OQ)));
      active = _mm256_and_ps(active, inside); // a ray that left the volume stops
      // Cell index: truncation, clamped to the last cell (inactive lanes clamped into the grid too).
      const __m256i ix = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qx), lastX));
      const __m256i iy = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qy), lastY));
      const __m256i iz = _mm256_max_epi32(_mm256_setzero_si256(), _mm256_min_epi32(_mm256_cvttps_epi32(qz), lastZ));
      const __m256i base = _mm256_add_epi32(ix, _mm256_add_epi32(_mm256_mullo_epi32(iy, strideY), _mm256_mullo_epi32(iz, strideZ)));
      const __m256i words =
          _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), bits32, _mm256_srli_epi32(base, 5), _mm256_castps_si256(active), 4);
      const __m256i bit = _mm256_and_si256(_mm256_srlv_epi32(words, _mm256_and_si256(base, low5)), bitOne);
      const __m256 occupied = _mm256_and_ps(active, _mm256_castsi256_ps(_mm256_cmpeq_epi32(bit, bitOne)));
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
      depth = _mm256_add_ps(depth, _mm256_and_ps(occupied, _mm256_mul_ps(sigma, _mm256_set1_ps(r.stepLengths[n]))));
      active = _mm256_and_ps(active, _mm256_cmp_ps(depth, stop, _CMP_LT_OQ));
    }
    alignas(32) float out[8];
    _mm256_store_ps(out, depth);
    for (int l = 0; l < 8 && d0 + l < r.directionCount; ++l) depthOut[d0 + l] = out[l];
  }
}
#endif

void VisibilityRays::march(float px, float py, float pz, float* depth) const {
#if defined(__x86_64__) && defined(__GNUC__)
  marchAvx2(*this, px, py, pz, depth);
#endif
}

} // namespace tv
