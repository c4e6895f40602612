#include "Rendering/Illumination/AmbientOcclusion/NeighbourhoodRuns.h"

#include "Rendering/GridInterpolation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

namespace tv {

std::vector<NeighbourOffset> neighbourhood(const std::array<int, 3>& size, const glm::dvec3& spacingMm, double radiusMm, int layers,
                                           glm::ivec3& reach) {
  std::vector<NeighbourOffset> all;
  reach = glm::ivec3(0);
  if (!(radiusMm > 0) || layers < 1) return all;
  for (int a = 0; a < 3; ++a) reach[a] = std::min(size[std::size_t(a)] - 1, int(std::floor(radiusMm / spacingMm[a])));
  for (int k = -reach.z; k <= reach.z; ++k)
    for (int j = -reach.y; j <= reach.y; ++j)
      for (int i = -reach.x; i <= reach.x; ++i) {
        const double d = glm::length(glm::dvec3(i, j, k) * spacingMm);
        if (d == 0.0 || d > radiusMm) continue;
        all.push_back({i, j, k, std::min(layers - 1, int(d / (radiusMm / layers)))});
      }
  return all;
}

std::pair<int, std::uint32_t> splitBetweenNodes(float position, int bins, std::uint32_t unit) {
  const int b = std::clamp(int(position), 0, bins - 2);
  return {b, std::uint32_t(double(position - float(b)) * double(unit) + 0.5)}; // round half up (lround is a libm call)
}

namespace {

/// The neighbourhood as runs, sorted by layer (then row): consecutive offsets along x of one
/// row and layer merged.
std::vector<NeighbourRun> neighbourRuns(std::vector<NeighbourOffset> offsets) {
  std::sort(offsets.begin(), offsets.end(), [](const NeighbourOffset& a, const NeighbourOffset& b) {
    return std::tie(a.layer, a.dk, a.dj, a.di) < std::tie(b.layer, b.dk, b.dj, b.di);
  });
  std::vector<NeighbourRun> runs;
  for (const NeighbourOffset& o : offsets) {
    if (!runs.empty()) {
      NeighbourRun& r = runs.back();
      if (r.layer == o.layer && r.dk == o.dk && r.dj == o.dj && r.hi + 1 == o.di) {
        r.hi = o.di;
        continue;
      }
    }
    runs.push_back({o.dj, o.dk, o.di, o.di, o.layer});
  }
  return runs;
}

/// counts[0..slots) = the sum over runs of (high - low) entries (modulo 2^32: exact while
/// the true sums are below it, whatever a row's running totals wrapped to), each run two
/// entries at fixed offsets (`deltas`: low, high per run, in counts) from `entry`. Slots in
/// 8-lane vectors (GCC vector extensions: AVX2 registers in the copies below, pairs of SSE2
/// registers in the baseline ones); always inlined into both.
using Counts8 = std::uint32_t __attribute__((vector_size(32)));
template <int Vectors>
inline __attribute__((always_inline)) void sumRunsBody(const std::uint32_t* entry, const std::ptrdiff_t* deltas, int count, std::uint32_t* counts) {
  Counts8 sum[Vectors] = {};
  for (int r = 0; r < count; ++r) {
    const std::uint32_t *low = entry + deltas[2 * r], *high = entry + deltas[2 * r + 1];
    for (int v = 0; v < Vectors; ++v) {
      Counts8 a, b;
      std::memcpy(&a, high + 8 * v, sizeof a);
      std::memcpy(&b, low + 8 * v, sizeof b);
      sum[v] += a - b;
    }
  }
  std::memcpy(counts, sum, sizeof sum);
}

// Profile (the same benchmark): with 16 bins a run is two rows of 16 counts; AVX2 takes two
// instructions for each where the baseline x86-64 target (SSE2) takes four. Chosen at run time.
using SumRuns = RunHistograms::SumRuns;
template <int Vectors>
void sumRunsBaseline(const std::uint32_t* entry, const std::ptrdiff_t* deltas, int count, std::uint32_t* counts) {
  sumRunsBody<Vectors>(entry, deltas, count, counts);
}
#if defined(__x86_64__) && defined(__GNUC__)
template <int Vectors>
__attribute__((target("avx2"))) void sumRunsAvx2(const std::uint32_t* entry, const std::ptrdiff_t* deltas, int count, std::uint32_t* counts) {
  sumRunsBody<Vectors>(entry, deltas, count, counts);
}
#endif

/// The kernel for `slots` counts (a multiple of 8): unrolled up to 32 (the bins knob's sweep
/// reaches 32), a loop over vectors beyond.
SumRuns sumRunsFor(int slots) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx2")) {
    switch (slots) {
    case 8: return &sumRunsAvx2<1>;
    case 16: return &sumRunsAvx2<2>;
    case 24: return &sumRunsAvx2<3>;
    case 32: return &sumRunsAvx2<4>;
    default: break;
    }
  }
#endif
  switch (slots) {
  case 8: return &sumRunsBaseline<1>;
  case 16: return &sumRunsBaseline<2>;
  case 24: return &sumRunsBaseline<3>;
  case 32: return &sumRunsBaseline<4>;
  default: return nullptr;
  }
}

void sumRunsAnyWidth(int slots, const std::uint32_t* entry, const std::ptrdiff_t* deltas, int count, std::uint32_t* counts) {
  std::fill(counts, counts + slots, 0u);
  for (int r = 0; r < count; ++r) {
    const std::uint32_t *low = entry + deltas[2 * r], *high = entry + deltas[2 * r + 1];
    for (int s = 0; s < slots; ++s) counts[s] += high[s] - low[s];
  }
}

} // namespace

RunHistograms::RunHistograms(const std::array<int, 3>& size, const glm::ivec3& reach, const std::vector<NeighbourOffset>& offsets, int layers,
                             int bins, const Positions& position, int slabPlanes, std::uint32_t unit)
    : size_(size), reach_(reach), bins_(bins), unit_(unit), slots_((bins + 7) / 8 * 8), rowLength_(size[0] + 1 + 2 * reach.x),
      rowsPerPlane_(size[1] + 2 * reach.y), sum_(sumRunsFor(slots_)), position_(position), layerEnd_(std::size_t(std::max(layers, 0)), 0) {
  const std::vector<NeighbourRun> runs = neighbourRuns(offsets);
  for (const NeighbourRun& r : runs) {
    const std::ptrdiff_t row = (std::ptrdiff_t(r.dk) * rowsPerPlane_ + r.dj) * rowLength_;
    deltas_.push_back((row + r.lo) * slots_);
    deltas_.push_back((row + r.hi + 1) * slots_);
    layerEnd_[std::size_t(r.layer)] = int(&r - runs.data()) + 1;
  }
  for (std::size_t l = 1; l < layerEnd_.size(); ++l) layerEnd_[l] = std::max(layerEnd_[l], layerEnd_[l - 1]); // layers without runs
  prefix_.resize(std::size_t(slabPlanes + 2 * reach.z) * std::size_t(rowsPerPlane_) * std::size_t(rowLength_) * std::size_t(slots_)); // huge pages: no cost until prepare writes them
}

void RunHistograms::counts(int i, int j, int k, std::uint32_t* out) const {
  const std::uint32_t* own = entry(i, j, k);
  int begin = 0;
  for (std::size_t l = 0; l < layerEnd_.size(); ++l) {
    const int end = layerEnd_[l];
    std::uint32_t* layer = out + l * std::size_t(slots_);
    if (sum_)
      sum_(own, deltas_.data() + 2 * begin, end - begin, layer);
    else
      sumRunsAnyWidth(slots_, own, deltas_.data() + 2 * begin, end - begin, layer);
    begin = end;
  }
}

void RunHistograms::prepare(int k0, int k1, CancelLatch& cancel) {
  firstPlane_ = k0 - reach_.z;
  const int planes = k1 - k0 + 2 * reach_.z;
  tbb::parallel_for(0, planes, [&](int p) {
    if (cancel.stop()) return;
    const int k = firstPlane_ + p;
    for (int j = -reach_.y; j < size_[1] + reach_.y; ++j) {
      std::uint32_t* out = const_cast<std::uint32_t*>(entry(-reach_.x, j, k));
      if (k < 0 || j < 0 || k >= size_[2] || j >= size_[1])
        std::fill(out, out + std::size_t(rowLength_) * std::size_t(slots_), 0u);
      else if (slots_ == 16)
        prefixRow<16>(out, j, k);
      else
        prefixRow<0>(out, j, k);
    }
  });
}

/// One padded row of entries. With `Slots` fixed (16) each entry's copy is a fixed-size one
/// (profile: the loop of any width, with its libc copy per entry, was 17 % of the build's
/// instructions; callgrind, the AO build at one thread); 0: `slots_` counts.
template <int Slots>
void RunHistograms::prefixRow(std::uint32_t* out, int j, int k) const {
  const int slots = Slots > 0 ? Slots : slots_;
  alignas(64) std::uint32_t running[Slots > 0 ? Slots : 256] = {};
  const int end = size_[0] + 1 + reach_.x;
  for (int e = -reach_.x; e < end; ++e, out += slots) {
    std::memcpy(out, running, std::size_t(slots) * sizeof(std::uint32_t));
    if (e < 0 || e >= size_[0]) continue;
    const auto [b, upper] = splitBetweenNodes(position_[gridIndex(size_, e, j, k)], bins_, unit_);
    running[b] += unit_ - upper;
    running[b + 1] += upper;
  }
}

} // namespace tv
