#pragma once
/// The light (or visibility) buffer of the slice-based models and the cone blur that gathers
/// it from slice to slice. The buffer carries a border of `pad` texels of 1 (unattenuated
/// light) around its nu x nv texels, so the blur runs over whole row segments (16 texels at a
/// time in vector registers) with no edge tests; and it keeps the
/// rectangle outside which every texel is exactly 1, so slices before the volume, and the air
/// around it, cost nothing.
#include "Core/Inline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <vector>

namespace tv::slicing {

/// Texels [aLo, aHi] x [bLo, bHi]; empty when aHi < aLo.
struct TexelRect {
  int aLo = 0, aHi = -1, bLo = 0, bHi = -1;
  bool empty() const { return aHi < aLo || bHi < bLo; }
  void add(int a0, int a1, int b) {
    if (a1 < a0) return;
    if (empty()) {
      *this = {a0, a1, b, b};
      return;
    }
    aLo = std::min(aLo, a0), aHi = std::max(aHi, a1), bLo = std::min(bLo, b), bHi = std::max(bHi, b);
  }
  void add(const TexelRect& o) {
    if (o.empty()) return;
    add(o.aLo, o.aHi, o.bLo);
    add(o.aLo, o.aHi, o.bHi);
  }
  TexelRect grown(int by, int nu, int nv) const {
    if (empty()) return *this;
    return {std::max(0, aLo - by), std::min(nu - 1, aHi + by), std::max(0, bLo - by), std::min(nv - 1, bHi + by)};
  }
};

struct LightBuffer {
  int nu = 0, nv = 0, pad = 0;
  std::size_t stride = 0;
  std::vector<float> data; ///< (nu + 2 pad) x (nv + 2 pad), all 1 at first

  void allocate(int u, int v, int border) {
    nu = u, nv = v, pad = border;
    stride = std::size_t(nu + 2 * pad);
    data.assign(stride * std::size_t(nv + 2 * pad), 1.f);
  }
  float* row(int b) { return &data[std::size_t(b + pad) * stride + std::size_t(pad)]; }
  const float* row(int b) const { return &data[std::size_t(b + pad) * stride + std::size_t(pad)]; }
  /// Texels aLo..aHi of row b from `from` (same nu x nv; any pads).
  void copyRow(const LightBuffer& from, int b, int aLo, int aHi) { std::copy(from.row(b) + aLo, from.row(b) + aHi + 1, row(b) + aLo); }
  /// Bilinear; reads 1 outside the grid.
  float at(float a, float b) const {
    if (!(a >= 0.f) || !(b >= 0.f) || a > float(nu - 1) || b > float(nv - 1)) return 1.f;
    const int a0 = std::min(int(a), nu - 2), b0 = std::min(int(b), nv - 2);
    const float fa = a - float(a0), fb = b - float(b0);
    const float* row0 = row(b0) + a0;
    const float* row1 = row0 + stride;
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
  /// Texels [aLo, aHi] of row b of `to` from `from` (whose pad is at least `reach`): per
  /// texel the taps summed in kernel order. 16 texels at a time, their sums kept in registers
  /// over all taps (profile, perf of Frame/multidirectional_occlusion: one pass per tap loaded
  /// and stored the row once per tap; the blur was a fifth of the frame). The same sums in the
  /// same order as a texel at a time: the same bits.
  TV_INLINE void applyRowBody(const LightBuffer& from, LightBuffer& to, int b, int aLo, int aHi) const {
    if (aHi < aLo) return;
    typedef float Lanes __attribute__((vector_size(32))); // GCC vector extensions: AVX in the copy below
    float* out = to.row(b) + aLo;
    const int n = aHi - aLo + 1;
    const Tap* first = taps.data();
    const Tap* end = first + taps.size();
    int a = 0;
    for (; a + 16 <= n; a += 16) {
      Lanes low{}, high{};
      for (const Tap* t = first; t != end; ++t) {
        const float* in = from.row(b + t->db) + aLo + t->da + a;
        Lanes x, y;
        std::memcpy(&x, in, sizeof x);
        std::memcpy(&y, in + 8, sizeof y);
        low += t->weight * x;
        high += t->weight * y;
      }
      std::memcpy(out + a, &low, sizeof low);
      std::memcpy(out + a + 8, &high, sizeof high);
    }
    for (; a < n; ++a) {
      float sum = 0.f;
      for (const Tap* t = first; t != end; ++t) sum += t->weight * from.row(b + t->db)[aLo + t->da + a];
      out[a] = sum;
    }
  }
  /// Never inlined, nor is the AVX copy: a caller compiled for FMA (the slice renderer's
  /// AVX2 row passes) would contract the weighted sums, and the two copies' bits would differ.
  __attribute__((noinline)) void applyRow(const LightBuffer& from, LightBuffer& to, int b, int aLo, int aHi) const {
    applyRowBody(from, to, b, aLo, aHi);
  }
#if defined(__x86_64__) && defined(__GNUC__)
  /// AVX without FMA: the baseline copy's operations, 8 lanes wide.
  __attribute__((target("avx2"), noinline)) void applyRowAvx2(const LightBuffer& from, LightBuffer& to, int b, int aLo, int aHi) const {
    applyRowBody(from, to, b, aLo, aHi);
  }
#endif
};

} // namespace tv::slicing
