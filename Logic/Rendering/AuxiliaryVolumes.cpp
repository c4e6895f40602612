#include "Rendering/AuxiliaryVolumes.h"

#include "Rendering/VolumeSampler.h"
#include "Rendering/VolumeRef.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tv {

namespace {

/// Can a value in [lo, hi] classify to non-zero opacity under the table? The entries the
/// table's linear lookup can read for such values run from floor to ceil of the range's
/// table positions; `next[i]` (the first entry at or after i with alpha > 0) answers in O(1).
struct VisibleRange {
  const TransferFunctionTable& table;
  std::vector<int> next;
  explicit VisibleRange(const TransferFunctionTable& t) : table(t), next(t.entries.size() + 1, int(t.entries.size())) {
    for (std::size_t i = t.entries.size(); i-- > 0;) next[i] = t.entries[i].a > 0.f ? int(i) : next[i + 1];
  }
  bool operator()(float lo, float hi) const {
    const int last = int(table.entries.size()) - 1;
    const int a = std::clamp(int(std::floor((lo - table.lo) * table.scale)), 0, last);
    const int b = std::clamp(int(std::ceil((hi - table.lo) * table.scale)), 0, last);
    return next[std::size_t(a)] <= b;
  }
};

#if defined(__x86_64__) && defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized" // GCC 12: _mm512_undefined inside the AVX-512 intrinsics
/// One row of cells (j, k) of a float volume, 16 cells at a time: the min and max of each
/// cell's 8 corners (the corner rows y, y + dy, z, z + dz; x + 1 is x itself in the last
/// column) and VisibleRange's test with a gather of `next`. Bit i of `row` (zeroed, nx bits)
/// is cell i. The same values and comparisons as the scalar loop.
__attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq,avx512bw"))) void visibleCellRowAvx512(
    const float* v, std::size_t nx, std::size_t dy, std::size_t dz, const VisibleRange& visible, std::uint16_t* row) {
  const float* r[4] = {v, v + dy, v + dz, v + dy + dz};
  const __m512 lo = _mm512_set1_ps(visible.table.lo), scale = _mm512_set1_ps(visible.table.scale);
  const __m512 last = _mm512_set1_ps(float(visible.table.entries.size() - 1));
  for (std::size_t i = 0; i < nx; i += 16) {
    const std::size_t left = nx - i;
    const __mmask16 here = left >= 16 ? __mmask16(0xffff) : __mmask16((1u << left) - 1u);
    const __mmask16 right = left >= 17 ? __mmask16(0xffff) : __mmask16((1u << (left - 1)) - 1u); // x + 1 inside
    __m512 small = _mm512_set1_ps(INFINITY), large = _mm512_set1_ps(-INFINITY);
    for (const float* corners : r) {
      const __m512 a = _mm512_maskz_loadu_ps(here, corners + i);
      const __m512 b = _mm512_mask_loadu_ps(a, right, corners + i + 1);
      small = _mm512_min_ps(small, _mm512_min_ps(a, b));
      large = _mm512_max_ps(large, _mm512_max_ps(a, b));
    }
    // clamp(floor(position), 0, last) and clamp(ceil(position), 0, last): equal for the finite positions
    const __m512 from = _mm512_min_ps(last, _mm512_max_ps(_mm512_setzero_ps(), _mm512_floor_ps(_mm512_mul_ps(_mm512_sub_ps(small, lo), scale))));
    const __m512 to = _mm512_min_ps(last, _mm512_max_ps(_mm512_setzero_ps(), _mm512_ceil_ps(_mm512_mul_ps(_mm512_sub_ps(large, lo), scale))));
    const __m512i first = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), here, _mm512_cvttps_epi32(from), visible.next.data(), 4);
    row[i / 16] = std::uint16_t(_mm512_mask_cmple_epi32_mask(here, first, _mm512_cvttps_epi32(to)));
  }
}
#pragma GCC diagnostic pop

bool cellRowsAvx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                          __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  return yes;
}
#else
bool cellRowsAvx512() { return false; }
void visibleCellRowAvx512(const float*, std::size_t, std::size_t, std::size_t, const VisibleRange&, std::uint16_t*) {}
#endif

constexpr std::size_t kHugePage = std::size_t(2) << 20;

} // namespace

void* allocateZeroPages(std::size_t bytes) {
#ifdef __linux__
  if (bytes >= 2 * kHugePage) {
    // Mapped directly, aligned to huge pages and advised to use them (the profile of the
    // gradient volume's build had a third of its time in 4 KB page faults).
    const std::size_t length = bytes + kHugePage;
    void* raw = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const std::uintptr_t start = std::uintptr_t(raw), aligned = (start + kHugePage - 1) & ~(kHugePage - 1);
    // Trim the head and the tail beyond the last page of the block (munmap takes whole pages;
    // freeZeroPages unmaps the block's pages).
    const std::size_t pageBytes = std::size_t(sysconf(_SC_PAGESIZE)), used = (bytes + pageBytes - 1) & ~(pageBytes - 1);
    if (aligned > start) munmap(raw, aligned - start);
    const std::size_t tail = length - (aligned - start) - used;
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + used), tail);
    madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(aligned);
  }
#endif
  if (void* p = std::calloc(bytes ? bytes : 1, 1)) return p;
  throw std::bad_alloc();
}

void freeZeroPages(void* p, std::size_t bytes) noexcept {
  if (!p) return;
#ifdef __linux__
  if (bytes >= 2 * kHugePage) {
    munmap(p, bytes);
    return;
  }
#endif
  std::free(p);
}

namespace {

/// Per axis and voxel index v: its brick, and the bricks of the cells having it as a corner
/// (cells v - 1 and v, clamped to the last cell, n - 2). Tabulated: no division per voxel.
struct AxisBricks {
  std::vector<int> own, cellLo, cellHi;
  AxisBricks() = default;
  AxisBricks(int n, int last, int brickSize) {
    const int lastCell = std::max(n - 2, 0);
    for (int v = 0; v < n; ++v) {
      own.push_back(std::min(v / brickSize, last));
      cellLo.push_back(std::min(std::min(std::max(v - 1, 0), lastCell) / brickSize, last));
      cellHi.push_back(std::min(std::min(v, lastCell) / brickSize, last));
    }
  }
};

/// What every task of a gradient build reads.
template <typename T>
struct GradientBuild {
  const VolumeSampler<T> sampler;
  const TransferFunctionTable::View view;
  const BrickLookup* bricks; ///< null: every voxel
  int nx, ny, nz;
  AxisBricks bx, by, bz;
  glm::vec3* gradients;
  bool empty(int bi, int bj, int bk) const { return bricks->emptyBrick({bi, bj, bk}); }
  /// The voxels [first, end) of the row whose brick along x is bi (the last brick takes the rest).
  std::pair<int, int> brickVoxels(int bi) const {
    const int i0 = bi * bricks->size;
    return {i0, bi == bricks->lastX ? nx : std::min(nx, i0 + bricks->size)};
  }
};

#if defined(__x86_64__) && defined(__GNUC__)
/// View::lookup(x).a for 8 values: the same operations per lane (min/max with the same NaN
/// handling, truncation, the blend as two products and a sum, no fused multiply-add), the
/// entries' alphas gathered: the same bits as the scalar lookup.
__attribute__((target("avx2"))) inline __m256 lookupAlpha8(const TransferFunctionTable::View& v, __m256 x) {
  const float* alphas = reinterpret_cast<const float*>(v.entries) + 3; // entry e's alpha: alphas[4 e]
  const __m256 t = _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(x, _mm256_set1_ps(v.lo)), _mm256_set1_ps(v.scale)), _mm256_setzero_ps()),
                                 _mm256_set1_ps(v.last));
  const __m256i i = _mm256_min_epi32(_mm256_cvttps_epi32(t), _mm256_set1_epi32(v.lastLow));
  const __m256 f = _mm256_sub_ps(t, _mm256_cvtepi32_ps(i));
  const __m256 a0 = _mm256_i32gather_ps(alphas, _mm256_slli_epi32(i, 2), 4);
  const __m256 a1 = _mm256_i32gather_ps(alphas, _mm256_slli_epi32(_mm256_add_epi32(i, _mm256_set1_epi32(v.next)), 2), 4);
  return _mm256_add_ps(_mm256_mul_ps(a0, _mm256_sub_ps(_mm256_set1_ps(1.f), f)), _mm256_mul_ps(a1, f));
}
/// Stores 8 (x, y, z) as 24 consecutive floats (glm::vec3 x 8): three shuffles into pairs,
/// three into quadruples, three 128-bit permutes.
__attribute__((target("avx2"))) inline void storeVec3x8(float* out, __m256 x, __m256 y, __m256 z) {
  const __m256 xy = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0)); // x0 x2 y0 y2 | x4 x6 y4 y6
  const __m256 yz = _mm256_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1)); // y1 y3 z1 z3 | ...
  const __m256 zx = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0)); // z0 z2 x1 x3 | ...
  const __m256 a = _mm256_shuffle_ps(xy, zx, _MM_SHUFFLE(2, 0, 2, 0)); // x0 y0 z0 x1 | x4 y4 z4 x5
  const __m256 b = _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0)); // y1 z1 x2 y2 | y5 z5 x6 y6
  const __m256 c = _mm256_shuffle_ps(zx, yz, _MM_SHUFFLE(3, 1, 3, 1)); // z2 x3 y3 z3 | z6 x7 y7 z7
  _mm256_storeu_ps(out, _mm256_permute2f128_ps(a, b, 0x20));
  _mm256_storeu_ps(out + 8, _mm256_permute2f128_ps(c, a, 0x30));
  _mm256_storeu_ps(out + 16, _mm256_permute2f128_ps(b, c, 0x31));
}
/// Alpha of x[i0, i1): 8 at a time; returns where the scalar tail starts.
__attribute__((target("avx2"))) int lookupAlphaRunAvx2(const TransferFunctionTable::View& v, const float* x, float* out, int i0, int i1) {
  int i = i0;
  for (; i + 8 <= i1; i += 8) _mm256_storeu_ps(out + i, lookupAlpha8(v, _mm256_loadu_ps(x + i)));
  return i;
}
/// The central differences of voxels [i0, i1) of a row, 1 <= i0, i1 <= n - 1 (no clamping),
/// 8 at a time; returns where the scalar tail starts. h: the row's alphas; previous / next:
/// the rows below and above; down / up: the row in the slices below and above.
__attribute__((target("avx2"))) int differenceRunAvx2(const float* h, const float* previous, const float* next, const float* down, const float* up,
                                                     glm::vec3* out, int i0, int i1) {
  const __m256 half = _mm256_set1_ps(0.5f);
  int i = i0;
  for (; i + 8 <= i1; i += 8)
    storeVec3x8(reinterpret_cast<float*>(out + i), _mm256_mul_ps(half, _mm256_sub_ps(_mm256_loadu_ps(h + i + 1), _mm256_loadu_ps(h + i - 1))),
                _mm256_mul_ps(half, _mm256_sub_ps(_mm256_loadu_ps(next + i), _mm256_loadu_ps(previous + i))),
                _mm256_mul_ps(half, _mm256_sub_ps(_mm256_loadu_ps(up + i), _mm256_loadu_ps(down + i))));
  return i;
}
#endif

/// Slices [k0, k1) of the gradient volume (GradientVolume::build). Inlined into each
/// instruction-set copy below.
template <bool Avx2, typename T>
TV_INLINE void gradientSlices(const GradientBuild<T>& b, int k0, int k1) {
  const int nx = b.nx, ny = b.ny, nz = b.nz;
  const std::size_t sliceSize = std::size_t(nx) * std::size_t(ny);
  // alpha of slices k - 1, k, k + 1 (clamped), rolling.
  std::vector<float> slices(3 * sliceSize);
  const bool sparse = b.bricks != nullptr;
  const int lastX = sparse ? b.bricks->lastX : 0;
  std::vector<char> brickColumn(std::size_t(lastX + 1));
  std::vector<std::pair<int, int>> runs; // the row's voxels to compute, [first, end)
  const T* voxels = b.sampler.voxels;
  std::vector<float> values(Avx2 && !std::is_same_v<T, float> ? std::size_t(nx) : 0); // a run's voxels as floats
  auto classifyRun = [&](const T* in, float* out, int i0, int i1) TV_INLINE_LAMBDA {
    int i = i0;
#if defined(__x86_64__) && defined(__GNUC__)
    if constexpr (Avx2) {
      const float* x = reinterpret_cast<const float*>(in);
      if constexpr (!std::is_same_v<T, float>) {
        for (int n = i0; n < i1; ++n) values[std::size_t(n)] = float(in[n]);
        x = values.data();
      }
      i = lookupAlphaRunAvx2(b.view, x, out, i0, i1);
    }
#endif
    for (; i < i1; ++i) out[i] = b.view.lookup(float(in[i])).a;
  };
  auto classify = [&](int k, float* out) {
    for (int j = 0; j < ny; ++j) {
      float* row = out + std::size_t(j) * std::size_t(nx);
      const T* in = voxels + std::size_t(k) * sliceSize + std::size_t(j) * std::size_t(nx);
      if (!sparse) {
        classifyRun(in, row, 0, nx);
        continue;
      }
      // A brick's voxels at a time: alpha of a voxel in an empty brick is 0 without a lookup.
      const int bj = b.by.own[std::size_t(j)], bk = b.bz.own[std::size_t(k)];
      for (int bi = 0; bi <= lastX; ++bi) {
        const auto [i0, i1] = b.brickVoxels(bi);
        if (b.empty(bi, bj, bk))
          std::fill(row + i0, row + i1, 0.f);
        else
          classifyRun(in, row, i0, i1);
      }
    }
  };
  int loaded[3] = {-1, -1, -1}; // slice held by each third
  auto alphaSlice = [&](int k) -> const float* {
    k = std::clamp(k, 0, nz - 1);
    const int slot = k % 3;
    if (loaded[slot] != k) {
      classify(k, slices.data() + std::size_t(slot) * sliceSize);
      loaded[slot] = k;
    }
    return slices.data() + std::size_t(slot) * sliceSize;
  };
  for (int k = k0; k != k1; ++k) {
    const int bk0 = sparse ? b.bz.cellLo[std::size_t(k)] : 0, bk1 = sparse ? b.bz.cellHi[std::size_t(k)] : 0;
    const float* below = alphaSlice(k - 1);
    const float* here = alphaSlice(k);
    const float* above = alphaSlice(k + 1);
    for (int j = 0; j < ny; ++j) {
      runs.clear();
      if (!sparse) {
        runs.push_back({0, nx});
      } else {
        const int bj0 = b.by.cellLo[std::size_t(j)], bj1 = b.by.cellHi[std::size_t(j)];
        bool any = false;
        for (int bi = 0; bi <= lastX; ++bi) {
          brickColumn[std::size_t(bi)] = !b.empty(bi, bj0, bk0) || !b.empty(bi, bj1, bk0) || !b.empty(bi, bj0, bk1) || !b.empty(bi, bj1, bk1);
          any = any || brickColumn[std::size_t(bi)];
        }
        if (!any) continue; // the row stays zero (its pages untouched)
        // Voxel i is a corner of cells i - 1 and i (clamped): it is needed when the brick column
        // of either is visible. Inside a brick both cells lie in it; only a brick's first and
        // last voxels need the per-voxel test.
        auto add = [&](int i0, int i1) {
          if (!runs.empty() && runs.back().second == i0) runs.back().second = i1;
          else runs.push_back({i0, i1});
        };
        auto needed = [&](int i) {
          return brickColumn[std::size_t(b.bx.cellLo[std::size_t(i)])] || brickColumn[std::size_t(b.bx.cellHi[std::size_t(i)])];
        };
        for (int bi = 0; bi <= lastX; ++bi) {
          const auto [i0, i1] = b.brickVoxels(bi);
          if (needed(i0)) add(i0, i0 + 1);
          if (i1 - i0 > 2 && brickColumn[std::size_t(bi)]) add(i0 + 1, i1 - 1);
          if (i1 - 1 > i0 && needed(i1 - 1)) add(i1 - 1, i1);
        }
      }
      const std::size_t row = std::size_t(j) * std::size_t(nx);
      const std::size_t rowDown = std::size_t(std::max(j - 1, 0)) * std::size_t(nx), rowUp = std::size_t(std::min(j + 1, ny - 1)) * std::size_t(nx);
      glm::vec3* out = b.gradients + std::size_t(k) * sliceSize + row;
      const float *h = here + row, *down = below + row, *up = above + row, *previous = here + rowDown, *next = here + rowUp;
      auto one = [&](int i) TV_INLINE_LAMBDA {
        const int il = std::max(i - 1, 0), ih = std::min(i + 1, nx - 1);
        out[i] = 0.5f * glm::vec3(h[ih] - h[il], next[i] - previous[i], up[i] - down[i]);
      };
      for (const auto& [i0, i1] : runs) {
        int i = i0;
#if defined(__x86_64__) && defined(__GNUC__)
        if constexpr (Avx2) { // 8 voxels at a time inside the row (no clamping), same operations
          if (i == 0 && i < i1) one(i++);
          if (i < i1) i = differenceRunAvx2(h, previous, next, down, up, out, i, std::min(i1, nx - 1));
        }
#endif
        for (; i < i1; ++i) one(i);
      }
    }
  }
}

template <typename T>
void gradientSlicesBaseline(const GradientBuild<T>& b, int k0, int k1) {
  gradientSlices<false>(b, k0, k1);
}
#if defined(__x86_64__) && defined(__GNUC__)
/// AVX2 without FMA: the same operations, so the same bits as the baseline copy.
template <typename T>
__attribute__((target("avx2"))) void gradientSlicesAvx2(const GradientBuild<T>& b, int k0, int k1) {
  gradientSlices<true>(b, k0, k1);
}
#endif

} // namespace

template <typename T>
GradientVolume GradientVolume::build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup* bricks) {
  GradientVolume g;
  g.size = volume.geometry.size;
  const int nx = int(g.size[0]), ny = int(g.size[1]), nz = int(g.size[2]);
  g.gradients.resize(volume.voxels.size()); // zero pages: untouched until written
  // Profile (perf, tv_slice_model_benchmark Build/spherical_harmonics, issue 20): the gradient
  // volume was ~1/3 of the SH volume's time - six TF lookups per voxel, and 85 MB zeroed and
  // then written. Now each voxel is classified once (alpha of a voxel in an empty brick is 0
  // without a lookup: every entry its brick's values can read has alpha 0), into three
  // rolling slices per task, and only the voxels a visible cell reads are written; a brick's
  // voxels at a time, without a test per voxel.
  const bool sparse = bricks && bricks->classData;
  const int size = sparse ? bricks->size : 1;
  GradientBuild<T> b{VolumeSampler<T>(volume), TransferFunctionTable::View(table), sparse ? bricks : nullptr, nx, ny, nz,
                     sparse ? AxisBricks(nx, bricks->lastX, size) : AxisBricks{}, sparse ? AxisBricks(ny, bricks->lastY, size) : AxisBricks{},
                     sparse ? AxisBricks(nz, bricks->lastZ, size) : AxisBricks{}, g.gradients.data()};
  void (*slices)(const GradientBuild<T>&, int, int) = gradientSlicesBaseline<T>;
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx2")) slices = gradientSlicesAvx2<T>;
#endif
  tbb::parallel_for(tbb::blocked_range<int>(0, nz, 16), [&](const tbb::blocked_range<int>& range) { slices(b, range.begin(), range.end()); });
  return g;
}

glm::vec3 GradientVolume::trilinear(const glm::vec3& p) const {
  return trilinearAt(gridCell(p, int(size[0]), int(size[1]), int(size[2])));
}

template <typename T>
BrickMinMax BrickMinMax::build(const Image<T>& volume, int brickSize) {
  BrickMinMax b;
  b.brickSize = brickSize;
  const auto& size = volume.geometry.size;
  for (int a = 0; a < 3; ++a) b.bricks[std::size_t(a)] = int((size[std::size_t(a)] + std::size_t(brickSize) - 1) / std::size_t(brickSize));
  const std::size_t count = std::size_t(b.bricks[0]) * std::size_t(b.bricks[1]) * std::size_t(b.bricks[2]);
  b.minimum.assign(count, 0.f);
  b.maximum.assign(count, 0.f);
  const VolumeSampler<T> sampler(volume);
  tbb::parallel_for(0, b.bricks[2], [&](int bk) {
    for (int bj = 0; bj < b.bricks[1]; ++bj)
      for (int bi = 0; bi < b.bricks[0]; ++bi) {
        float lo = INFINITY, hi = -INFINITY;
        // One voxel of overlap: a sample in the brick interpolates up to the next voxel.
        const int i0 = bi * brickSize, j0 = bj * brickSize, k0 = bk * brickSize;
        const int i1 = std::min(i0 + brickSize, int(size[0]) - 1), j1 = std::min(j0 + brickSize, int(size[1]) - 1),
                  k1 = std::min(k0 + brickSize, int(size[2]) - 1);
        for (int k = k0; k <= k1; ++k)
          for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
              const float v = sampler.at(i, j, k);
              lo = std::min(lo, v);
              hi = std::max(hi, v);
            }
        b.minimum[b.index(bi, bj, bk)] = lo;
        b.maximum[b.index(bi, bj, bk)] = hi;
      }
  });
  return b;
}

template <typename T>
CellOccupancy CellOccupancy::build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup* bricks) {
  const VisibleRange visible(table);
  // A cell's 8 voxels lie in its brick's min/max range (the brick reads one voxel past its
  // end), so a cell in an empty brick is empty: no corners to read.
  const std::uint8_t* classes = bricks ? bricks->classData : nullptr;
  const std::size_t brickSize = bricks ? std::size_t(bricks->size) : 1;
  const auto& size = volume.geometry.size;
  const std::size_t nx = size[0], ny = size[1], nz = size[2], count = nx * ny * nz;
  CellOccupancy c;
  c.bits.assign((count + 63) / 64, 0);
  const T* v = volume.voxels.data();
  if constexpr (std::is_same_v<T, float>) {
    if (cellRowsAvx512() && nx >= 1) {
      // Rows of cells in parallel, 16 cells a vector (perf: the per-cell loop was 20-30 ms of
      // the SH build). Every cell is tested: one in an empty brick is invisible anyway (its
      // corners lie in the brick's range, and a sub-range of an invisible range is invisible).
      // A row's bits go into the words it overlaps; words shared by two rows take an atomic or.
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ny * nz, 16), [&](const tbb::blocked_range<std::size_t>& rows) {
        std::vector<std::uint16_t> row((nx + 63) / 64 * 4 + 4, 0);
        for (std::size_t r = rows.begin(); r < rows.end(); ++r) {
          const std::size_t j = r % ny, k = r / ny, start = r * nx;
          std::fill(row.begin(), row.end(), std::uint16_t(0));
          visibleCellRowAvx512(v + start, nx, j + 1 < ny ? nx : 0, k + 1 < nz ? nx * ny : 0, visible, row.data());
          const unsigned shift = unsigned(start & 63);
          for (std::size_t w = 0; w * 64 < nx; ++w) {
            std::uint64_t bits;
            std::memcpy(&bits, row.data() + 4 * w, sizeof bits);
            if (!bits) continue;
            std::uint64_t* target = &c.bits[(start >> 6) + w];
            __atomic_fetch_or(target, bits << shift, __ATOMIC_RELAXED);
            if (shift && (bits >> (64 - shift))) __atomic_fetch_or(target + 1, bits >> (64 - shift), __ATOMIC_RELAXED);
          }
        }
      });
      return c;
    }
  }
  // Words of 64 cells in x order: each task writes whole words, so no two share one.
  // Per x its brick column and per row its row of brick classes, so a cell's brick costs no
  // division (three per cell were most of this build: 26 ms of the SH build's ~300, perf).
  std::vector<std::uint32_t> brickX(nx);
  for (std::size_t i = 0; i < nx; ++i) brickX[i] = std::uint32_t(i / brickSize);
  tbb::parallel_for(std::size_t(0), c.bits.size(), [&](std::size_t word) {
    std::uint64_t bits = 0;
    // (i, j, k) of the word's first cell, then stepped along with n (no division per cell).
    std::size_t i = (word * 64) % nx, j = (word * 64 / nx) % ny, k = word * 64 / (nx * ny);
    auto rowOfClasses = [&] {
      return classes && k < nz ? classes + bricks->strideY * (j / brickSize) + bricks->strideZ * (k / brickSize) : nullptr;
    };
    const std::uint8_t* row = rowOfClasses();
    for (std::size_t n = word * 64; n < std::min(count, word * 64 + 64); ++n) {
      if (!row || row[brickX[i]] == 0) {
        const std::size_t dx = i + 1 < nx ? 1 : 0, dy = j + 1 < ny ? nx : 0, dz = k + 1 < nz ? nx * ny : 0;
        const T* p = v + n;
        const T corners[8] = {p[0], p[dx], p[dy], p[dy + dx], p[dz], p[dz + dx], p[dz + dy], p[dz + dy + dx]};
        const T lo = *std::min_element(corners, corners + 8), hi = *std::max_element(corners, corners + 8);
        if (visible(float(lo), float(hi))) bits |= std::uint64_t(1) << (n - word * 64);
      }
      if (++i == nx) {
        i = 0;
        if (++j == ny) {
          j = 0;
          ++k;
        }
        row = rowOfClasses();
      }
    }
    c.bits[word] = bits;
  });
  return c;
}

#define TV_INSTANTIATE(T)                                                                      \
  template CellOccupancy CellOccupancy::build<T>(const Image<T>&, const TransferFunctionTable&, const BrickLookup*); \
  template GradientVolume GradientVolume::build<T>(const Image<T>&, const TransferFunctionTable&, const BrickLookup*); \
  template BrickMinMax BrickMinMax::build<T>(const Image<T>&, int);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

namespace {

/// In place: each non-zero entry becomes its chessboard distance (in bricks, at most 255) to
/// the nearest zero entry of the brick grid.
void chessboardDistance(std::vector<std::uint8_t>& distance, const BrickMinMax& bricks) {
  // A forward and a backward raster pass, each over the 13 already visited of the 26
  // neighbours (exact for this metric). Written here because ITK's distance maps are
  // Euclidean, and the brick grid has only thousands of cells. A row at a time: the 12
  // neighbours in the rows before it are final, so their minimum runs over the whole row in
  // vector lanes; only the neighbour before it along the row is a sweep, one minimum per brick
  // (brick by brick, the chain of 13 minima was ~1.3 ms per pass on Colin27's 116 k bricks of 4).
  const int nx = bricks.bricks[0], ny = bricks.bricks[1], nz = bricks.bricks[2];
  if (nx <= 0 || ny <= 0 || nz <= 0) return;
  std::vector<std::uint8_t> best(std::size_t(nx), 0);
  auto next = [](std::uint8_t d) TV_INLINE_LAMBDA { return std::uint8_t(d == 255 ? 255 : d + 1); }; // saturating: 255 is "far"
  auto pass = [&](int sign) {
    for (int kc = 0; kc < nz; ++kc)
      for (int jc = 0; jc < ny; ++jc) {
        const int k = sign > 0 ? kc : nz - 1 - kc, j = sign > 0 ? jc : ny - 1 - jc;
        std::uint8_t* row = distance.data() + bricks.index(0, j, k);
        std::copy(row, row + nx, best.begin());
        // The rows already visited: (j - sign, k) and the 9 of plane k - sign, each with its
        // three bricks di = -1, 0, 1 along the row.
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj) {
            if (dk == 0 && dj != 1) continue;
            const int jj = j - sign * (dk == 0 ? 1 : dj), kk = k - sign * dk;
            if (jj < 0 || jj >= ny || kk < 0 || kk >= nz) continue;
            const std::uint8_t* other = distance.data() + bricks.index(0, jj, kk);
            for (int di = -1; di <= 1; ++di) {
              const int lo = std::max(0, -di), hi = std::min(nx, nx - di);
              std::uint8_t* b = best.data();
              for (int i = lo; i < hi; ++i) b[i] = std::min(b[i], next(other[i + di]));
            }
          }
        // Along the row, in the pass's direction (a visible brick's 0 stays: min(0, x) = 0).
        if (sign > 0) {
          for (int i = 1; i < nx; ++i) best[std::size_t(i)] = std::min(best[std::size_t(i)], next(best[std::size_t(i - 1)]));
        } else {
          for (int i = nx - 2; i >= 0; --i) best[std::size_t(i)] = std::min(best[std::size_t(i)], next(best[std::size_t(i + 1)]));
        }
        std::copy(best.begin(), best.end(), row);
      }
  };
  pass(+1);
  pass(-1);
}

} // namespace

std::vector<std::uint8_t> classifyBricks(const BrickMinMax& bricks, const TransferFunctionTable& table) {
  std::vector<std::uint8_t> distance(bricks.minimum.size());
  const VisibleRange visible(table);
  for (std::size_t n = 0; n < distance.size(); ++n) distance[n] = visible(bricks.minimum[n], bricks.maximum[n]) ? 0 : 255;
  chessboardDistance(distance, bricks);
  return distance;
}

std::vector<std::uint8_t> visibleReach(const BrickMinMax& bricks, const std::vector<std::uint8_t>& classes) {
  std::vector<std::uint8_t> reach(classes.size());
  for (std::size_t n = 0; n < reach.size(); ++n) reach[n] = classes[n] == 0 ? 255 : 0;
  chessboardDistance(reach, bricks);
  return reach;
}

} // namespace tv
