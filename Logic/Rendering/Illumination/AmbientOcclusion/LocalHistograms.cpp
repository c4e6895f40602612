#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"

#include "Rendering/Illumination/AmbientOcclusion/NeighbourhoodRuns.h"

#include "Core/Error.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/VolumeRef.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace tv {

namespace {

/// A layer's counts (in 1/unit; `scale` turns them into 1/255 of the layer) as bytes, each
/// node's byte the difference of the rounded cumulative sums: the cumulative sums stay exact
/// to 1/510 (what carrying the rounding from bin to bin did). A function of its own on locals:
/// inside the build's lambdas every byte store (char aliases anything) made gcc reload the
/// captured sizes, and the loop took ~1,300 instructions a point (callgrind).
void storeLayer(const std::uint32_t* __restrict counts, int bins, float scale, std::uint8_t* __restrict out) {
  std::uint32_t cumulative = 0;
  std::int32_t previous = 0;
  for (int b = 0; b < bins; ++b) {
    cumulative += counts[b];
    const std::int32_t rounded = std::int32_t(float(std::int32_t(cumulative)) * scale + 0.5f); // round half up
    out[b] = std::uint8_t(rounded - previous);
    previous = rounded;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
/// storeLayer for 16 bins in AVX2: the cumulative sums as two in-lane prefix scans plus the
/// carries, the same conversion, product and sum per lane as the scalar loop (no fused
/// multiply-add: "avx2" only), the differences' low bytes packed: the scalar loop's bytes,
/// bit for bit (AO renders of both identical; AmbientOcclusionTest checks the bytes against a
/// neighbour-by-neighbour count, which a lane out of place fails). Profile (perf, the AO build
/// of tv_slice_model_benchmark): the scalar loop, 48 dependent iterations a point, was a fifth
/// of the point loop; the histograms went from 101-106 to 88-90 ms (medians of 11).
__attribute__((target("avx2"))) inline __m256i prefixSums128(__m256i v) { // inclusive, each 128-bit half on its own
  v = _mm256_add_epi32(v, _mm256_slli_si256(v, 4));
  return _mm256_add_epi32(v, _mm256_slli_si256(v, 8));
}
__attribute__((target("avx2"))) inline __m256i roundedScaled(__m256i c, __m256 scale) {
  return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(c), scale), _mm256_set1_ps(0.5f)));
}
__attribute__((target("avx2"))) void storeLayer16Avx2(const std::uint32_t* __restrict counts, int /* bins: 16 */, float scale,
                                                     std::uint8_t* __restrict out) {
  const __m256i zero = _mm256_setzero_si256();
  __m256i low = prefixSums128(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(counts)));
  __m256i high = prefixSums128(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(counts + 8)));
  low = _mm256_add_epi32(low, _mm256_blend_epi32(zero, _mm256_permutevar8x32_epi32(low, _mm256_set1_epi32(3)), 0xF0));
  high = _mm256_add_epi32(high, _mm256_blend_epi32(zero, _mm256_permutevar8x32_epi32(high, _mm256_set1_epi32(3)), 0xF0));
  high = _mm256_add_epi32(high, _mm256_permutevar8x32_epi32(low, _mm256_set1_epi32(7)));
  const __m256 s = _mm256_set1_ps(scale);
  const __m256i rLow = roundedScaled(low, s), rHigh = roundedScaled(high, s);
  const __m256i shift = _mm256_setr_epi32(7, 0, 1, 2, 3, 4, 5, 6); // lane i takes lane i - 1
  const __m256i previousLow = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(rLow, shift), zero, 0x01);
  const __m256i previousHigh = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(rHigh, shift), _mm256_permutevar8x32_epi32(rLow, shift), 0x01);
  const __m256i pick = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, //
                                        0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  const __m256i bytesLow = _mm256_shuffle_epi8(_mm256_sub_epi32(rLow, previousLow), pick);    // 4 bytes at dwords 0 and 4
  const __m256i bytesHigh = _mm256_shuffle_epi8(_mm256_sub_epi32(rHigh, previousHigh), pick);
  const __m256i packed = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(bytesLow, _mm256_setr_epi32(0, 4, 0, 0, 0, 0, 0, 0)),
                                            _mm256_permutevar8x32_epi32(bytesHigh, _mm256_setr_epi32(0, 0, 0, 4, 0, 0, 0, 0)), 0x0C);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(packed));
}
#endif

using StoreLayer = void (*)(const std::uint32_t*, int, float, std::uint8_t*);
/// storeLayer, or its AVX2 copy for 16 bins where the CPU has AVX2.
StoreLayer storeLayerFor(int bins) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (bins == 16 && __builtin_cpu_supports("avx2")) return &storeLayer16Avx2;
#endif
  (void)bins;
  return &storeLayer;
}

/// k-means (Lloyd) with k-means++ seeding from a fixed seed; deterministic.
/// `checkCancel` runs before each seeding step and iteration (it throws to stop).
template <typename CheckCancel>
std::vector<float> kMeans(const std::vector<float>& points, std::size_t dimension, int k, int iterations, CheckCancel checkCancel) {
  const std::size_t n = points.size() / dimension;
  std::vector<float> centres;
  if (n == 0) return centres;
  k = std::min<int>(k, int(n));
  std::mt19937_64 engine(11);
  auto distance = [&](const float* a, const float* b) {
    float s = 0.f;
    for (std::size_t d = 0; d < dimension; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
  };
  centres.insert(centres.end(), points.begin(), points.begin() + std::ptrdiff_t(dimension));
  std::vector<float> nearest(n, std::numeric_limits<float>::infinity());
  for (int c = 1; c < k; ++c) {
    checkCancel();
    const float* last = &centres[std::size_t(c - 1) * dimension];
    double total = 0;
    for (std::size_t p = 0; p < n; ++p) total += nearest[p] = std::min(nearest[p], distance(&points[p * dimension], last));
    if (!(total > 0)) break; // fewer distinct histograms than clusters
    double pick = std::uniform_real_distribution<double>(0.0, total)(engine);
    std::size_t chosen = 0;
    for (; chosen + 1 < n && (pick -= nearest[chosen]) > 0; ++chosen) {}
    centres.insert(centres.end(), points.begin() + std::ptrdiff_t(chosen * dimension), points.begin() + std::ptrdiff_t((chosen + 1) * dimension));
  }
  const std::size_t clusters = centres.size() / dimension;
  std::vector<std::uint32_t> assignment(n);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    checkCancel();
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t p) {
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t c = 0; c < clusters; ++c) {
        const float d = distance(&points[p * dimension], &centres[c * dimension]);
        if (d < best) best = d, assignment[p] = std::uint32_t(c);
      }
    });
    std::vector<double> sums(centres.size(), 0.0);
    std::vector<std::size_t> counts(clusters, 0);
    for (std::size_t p = 0; p < n; ++p) { // serial: the same sums for any thread count
      ++counts[assignment[p]];
      for (std::size_t d = 0; d < dimension; ++d) sums[assignment[p] * dimension + d] += points[p * dimension + d];
    }
    for (std::size_t c = 0; c < clusters; ++c)
      if (counts[c])
        for (std::size_t d = 0; d < dimension; ++d) centres[c * dimension + d] = float(sums[c * dimension + d] / double(counts[c]));
  }
  return centres;
}

} // namespace

template <typename T>
LocalHistograms LocalHistograms::build(const Image<T>& volume, const AmbientOcclusionSettings& s, ProgressReporter& progress) {
  CancelLatch cancel(progress);
  const Geometry& g = volume.geometry;
  LocalHistograms h;
  h.layers = std::clamp(s.layers, 1, 16);
  h.bins = std::clamp(s.bins, 2, 256);
  h.layerThicknessMm = std::max(0.0, s.radiusMm) / h.layers;
  glm::dvec3 gridSpacing(1.0);
  for (int a = 0; a < 3; ++a) {
    const int n = int(g.size[std::size_t(a)]);
    h.size[std::size_t(a)] = std::max(2, int(std::lround((n - 1) * std::clamp(s.resolutionScale, 0.01, 1.0))) + 1);
    h.volumeToGrid[a] = n > 1 ? float(h.size[std::size_t(a)] - 1) / float(n - 1) : 1.f;
    gridSpacing[a] = g.spacing[a] / double(h.volumeToGrid[a]);
  }
  const std::array<int, 3> gs = h.size;
  const std::size_t points = std::size_t(gs[0]) * std::size_t(gs[1]) * std::size_t(gs[2]);
  const auto [lowest, highest] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
  const double lo = double(*lowest), range = std::max(1e-12, double(*highest) - lo);
  for (int b = 0; b < h.bins; ++b) h.binValue.push_back(float(lo + range * b / (h.bins - 1)));

  // 1. The volume box-filtered onto the grid (each point averages the voxels within half a
  //    grid spacing), and its position among the nodes (integer part: the node below,
  //    fraction: the weight of the next node). Separable: per axis and grid coordinate the
  //    window of voxels, summed along x, then over the window's planes, then along y.
  //    Profile (issue 20, the AO build at one thread): the 3-D loop per point was ~100 ms of
  //    ~700, and page faults of the temporaries (10 us each on this VM) as much again: every
  //    large buffer here comes from huge pages (allocateZeroPages).
  using Buffer = std::vector<float, ZeroPageAllocator<float>>;
  const int nx = int(g.size[0]), ny = int(g.size[1]);
  std::array<std::vector<std::pair<int, int>>, 3> window; // per axis, per grid coordinate: first and last voxel
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < gs[std::size_t(a)]; ++c) {
      const double centre = double(c) / double(h.volumeToGrid[a]), half = 0.5 / double(h.volumeToGrid[a]);
      window[std::size_t(a)].push_back({std::max(0, int(std::ceil(centre - half))),
                                        std::min(int(g.size[std::size_t(a)]) - 1, int(std::floor(centre + half)))});
    }
  Buffer value(points), position(points);
  tbb::parallel_for(0, gs[2], [&](int gk) {
    if (cancel.stop()) return;
    // Per grid plane: the z window's sum of each voxel row (contiguous, vectorised), its x
    // windows, then the y windows of those.
    std::vector<double> column(std::size_t(nx), 0.0), rows(std::size_t(gs[0]) * std::size_t(ny), 0.0), sums(std::size_t(gs[0]), 0.0);
    const auto [k0, k1] = window[2][std::size_t(gk)];
    for (int j = 0; j < ny; ++j) {
      std::fill(column.begin(), column.end(), 0.0);
      for (int k = k0; k <= k1; ++k) {
        const T* __restrict row = &volume.voxels[(std::size_t(k) * std::size_t(ny) + std::size_t(j)) * std::size_t(nx)];
        double* __restrict c = column.data();
        for (int i = 0; i < nx; ++i) c[i] += double(row[i]);
      }
      double* out = &rows[std::size_t(j) * std::size_t(gs[0])];
      for (int gi = 0; gi < gs[0]; ++gi) {
        double sum = 0;
        for (int i = window[0][std::size_t(gi)].first; i <= window[0][std::size_t(gi)].second; ++i) sum += column[std::size_t(i)];
        out[gi] = sum;
      }
    }
    for (int gj = 0; gj < gs[1]; ++gj) {
      const auto [j0, j1] = window[1][std::size_t(gj)];
      std::fill(sums.begin(), sums.end(), 0.0);
      for (int j = j0; j <= j1; ++j) {
        const double* __restrict in = &rows[std::size_t(j) * std::size_t(gs[0])];
        double* __restrict acc = sums.data();
        for (int gi = 0; gi < gs[0]; ++gi) acc[gi] += in[gi];
      }
      for (int gi = 0; gi < gs[0]; ++gi) {
        const int count = std::max(0, window[0][std::size_t(gi)].second - window[0][std::size_t(gi)].first + 1) * std::max(0, j1 - j0 + 1) *
                          std::max(0, k1 - k0 + 1);
        const std::size_t n = gridIndex(gs, gi, gj, gk);
        value[n] = float(count ? sums[std::size_t(gi)] / count : lo);
        position[n] = float(std::clamp((double(value[n]) - lo) / range * (h.bins - 1), 0.0, double(h.bins - 1)));
      }
    }
  });
  cancel.throwIfStopped();

  // 2. Points whose whole neighbourhood box holds one value (air, uniform tissue) need no
  //    loop over it: a separable running min and max over the box. "One value" within 1 % of
  //    a node spacing (scanner noise in the air): the layers' opacities then err by at most
  //    1 % of the TF's opacity change between two nodes.
  glm::ivec3 reach;
  const std::vector<NeighbourOffset> offsets = neighbourhood(gs, gridSpacing, s.radiusMm, h.layers, reach);
  std::vector<std::uint32_t> layerCount(std::size_t(h.layers), 0u); // neighbours per layer
  for (const NeighbourOffset& o : offsets) ++layerCount[std::size_t(o.layer)];
  std::vector<float> weight; // a neighbour's share of its layer
  for (std::uint32_t c : layerCount) weight.push_back(c > 0 ? 1.f / float(c) : 0.f);
  // Profile (perf, tv_slice_model_benchmark Build/ambient_occlusion, issue 20): these passes
  // ran a division and a modulo per point to find its row (now row by row), then the window
  // per point (now per offset over a whole row: contiguous, vectorised).
  Buffer lowBox = value, highBox = value, lowIn(points), highIn(points);
  for (int a = 0; a < 3; ++a) {
    if (reach[a] == 0) continue;
    const std::ptrdiff_t stride = a == 0 ? 1 : a == 1 ? gs[0] : std::ptrdiff_t(gs[0]) * gs[1];
    lowIn.swap(lowBox), highIn.swap(highBox);
    tbb::parallel_for(0, gs[2], [&](int gk) {
      for (int gj = 0; gj < gs[1]; ++gj) {
        const std::size_t row = gridIndex(gs, 0, gj, gk);
        float* __restrict l = &lowBox[row];
        float* __restrict u = &highBox[row];
        const float* __restrict li = &lowIn[row];
        const float* __restrict ui = &highIn[row];
        std::copy(li, li + gs[0], l);
        std::copy(ui, ui + gs[0], u);
        const int at = a == 1 ? gj : gk;
        for (int d = -reach[a]; d <= reach[a]; ++d) {
          if (d == 0) continue;
          // Along x the points whose neighbour at d is in the row; along y or z the whole row
          // or none.
          const int first = a == 0 ? std::max(0, -d) : (at + d >= 0 && at + d < gs[std::size_t(a)] ? 0 : gs[0]);
          const int last = a == 0 ? std::min(gs[0], gs[0] - d) : gs[0];
          for (int gi = first; gi < last; ++gi) {
            l[gi] = std::min(l[gi], li[gi + d * stride]);
            u[gi] = std::max(u[gi], ui[gi + d * stride]);
          }
        }
      }
    });
  }

  // 3. The histogram of grid point n, as fractions of each layer (outside the grid counts
  //    as empty space).
  //
  // Profile (perf, tv_slice_model_benchmark Build/ambient_occlusion, issue 20): ~257
  // neighbours x 2 scattered bin updates per point were most of the build, bound by the
  // chain of read-modify-writes through the partial histograms. The neighbourhood is a union
  // of runs of consecutive offsets along x in one row and one layer (at a radius of 4 grid
  // spacings: 257 offsets in ~110 runs), and the histogram of a run is the difference of two
  // prefix histograms of its row: a point then costs two contiguous reads of `bins` counts per
  // run, independent rows of adds that vectorise, instead of a dependent scatter per
  // neighbour. The counts are integers (a neighbour's weight split between its two nodes in
  // 1/65536), so the sums are exact whatever the order. Why by hand: ITK's neighbourhood
  // operators filter a box or a ball of one kernel, not per-bin histograms over shells.
  const std::size_t dimension = std::size_t(h.layers * h.bins);
  const int bins = h.bins;
  const float uniformTolerance = float(0.01 * range / (h.bins - 1));
  // A neighbour's weight in the integer counts: 1/65536, or coarser where a layer holds so many
  // neighbours that its sum would pass 2^32.
  const std::uint32_t layerMost = std::max(1u, *std::max_element(layerCount.begin(), layerCount.end()));
  const std::uint32_t unit = std::uint32_t(std::min<std::uint64_t>(1u << 16, 0xffffffffu / (std::uint64_t(layerMost) + 1)));
  // Counts of point n (slot b of layer l: the weight of the layer's neighbours at node b, in
  // 1/unit).
  auto countsOf = [&](const RunHistograms& runs, std::size_t n, int gi, int gj, int gk, std::uint32_t* counts) {
    const bool interior = gi >= reach.x && gj >= reach.y && gk >= reach.z && gi < gs[0] - reach.x && gj < gs[1] - reach.y &&
                          gk < gs[2] - reach.z;
    if (interior && highBox[n] - lowBox[n] <= uniformTolerance) {
      const auto [b, upper] = splitBetweenNodes(position[n], bins, unit);
      for (int l = 0; l < h.layers; ++l) {
        std::uint32_t* c = counts + std::size_t(l * runs.slots());
        std::fill(c, c + runs.slots(), 0u);
        c[b] = layerCount[std::size_t(l)] * (unit - upper);
        c[b + 1] = layerCount[std::size_t(l)] * upper;
      }
      return;
    }
    runs.counts(gi, gj, gk, counts);
  };
  // The histogram of point n as fractions of each layer (clustering).
  auto histogram = [&](const RunHistograms& runs, std::size_t n, float* out) {
    thread_local std::vector<std::uint32_t> counts;
    counts.resize(std::size_t(h.layers * runs.slots()));
    const int gi = int(n % std::size_t(gs[0])), gj = int((n / std::size_t(gs[0])) % std::size_t(gs[1])),
              gk = int(n / (std::size_t(gs[0]) * std::size_t(gs[1])));
    countsOf(runs, n, gi, gj, gk, counts.data());
    out[dimension] = 0.f;
    for (int l = 0; l < h.layers; ++l) {
      const float scale = weight[std::size_t(l)] / float(unit);
      const std::uint32_t* c = &counts[std::size_t(l * runs.slots())];
      for (int b = 0; b < bins; ++b) out[std::size_t(l * bins + b)] = float(std::int32_t(c[b])) * scale;
    }
  };

  if (s.clusters <= 0) { // one table row per point, a slab of planes at a time (bounded memory)
    h.histograms.resize(points * dimension);
    const int slab = std::min(gs[2], std::max(8, 4 * reach.z));
    RunHistograms runs(gs, reach, offsets, h.layers, bins, position, slab, unit);
    const std::size_t plane = std::size_t(gs[0]) * std::size_t(gs[1]);
    std::vector<float> byteScale; // a count in 1/unit as 1/255 of its layer
    for (float w : weight) byteScale.push_back(255.f * w / float(unit));
    const StoreLayer store = storeLayerFor(bins);
    for (int k0 = 0; k0 < gs[2]; k0 += slab) {
      const int k1 = std::min(gs[2], k0 + slab);
      runs.prepare(k0, k1, cancel);
      cancel.throwIfStopped();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(std::size_t(k0) * plane, std::size_t(k1) * plane, 256), [&](const tbb::blocked_range<std::size_t>& block) {
        // Profile (callgrind of the whole AO frame, issue 20): this loop was 1.16 G
        // instructions, ~1450 a point: a virtual cancel poll, two 64-bit divisions for the
        // point's coordinates, and a libm lround per layer of the uniform points. Now one poll
        // per block, coordinates stepped along the block, the layers' scales and counts once.
        if (cancel.stop()) return;
        std::vector<std::uint32_t> counts(std::size_t(h.layers * runs.slots()));
        int gi = int(block.begin() % std::size_t(gs[0])), gj = int((block.begin() / std::size_t(gs[0])) % std::size_t(gs[1])),
            gk = int(block.begin() / plane);
        for (std::size_t n = block.begin(); n != block.end(); ++n) {
          countsOf(runs, n, gi, gj, gk, counts.data());
          if (++gi == gs[0]) {
            gi = 0;
            if (++gj == gs[1]) gj = 0, ++gk;
          }
          std::uint8_t* stored = &h.histograms[n * dimension];
          for (int l = 0; l < h.layers; ++l)
            store(&counts[std::size_t(l * runs.slots())], bins, byteScale[std::size_t(l)], stored + l * bins);
        }
      });
      cancel.throwIfStopped();
    }
    return h;
  }
  // Clustered: train on a fixed pseudo-random subset (a regular stride would alias with the
  // grid's rows) of at most 20,000 points, then assign every point. Most points of a scan
  // lie in air or inside tissue, where every layer holds one value; those would take most
  // clusters, so the subset keeps at most 5 % of them and fills the rest with mixed
  // neighbourhoods - the surfaces that are actually seen.
  h.cluster.resize(points);
  std::vector<std::size_t> order(points);
  for (std::size_t n = 0; n < points; ++n) order[n] = n;
  std::mt19937_64 engine(5);
  std::shuffle(order.begin(), order.end(), engine);
  const std::size_t wanted = std::min<std::size_t>(points, 20000), uniformLimit = std::max<std::size_t>(1, wanted / 20);
  RunHistograms runs(gs, reach, offsets, h.layers, bins, position, gs[2], unit); // every plane: training reads points anywhere
  runs.prepare(0, gs[2], cancel);
  cancel.throwIfStopped();
  std::vector<float> training, candidate(dimension + 1);
  std::size_t uniformKept = 0;
  for (std::size_t t = 0; t < order.size() && training.size() < wanted * dimension; ++t) {
    if (t % 256 == 0) cancel.throwIfStopped();
    const bool uniform = highBox[order[t]] - lowBox[order[t]] <= uniformTolerance;
    if (uniform && uniformKept >= uniformLimit) continue;
    histogram(runs, order[t], candidate.data());
    uniformKept += uniform;
    training.insert(training.end(), candidate.begin(), candidate.begin() + std::ptrdiff_t(dimension));
  }
  h.centroids = kMeans(training, dimension, s.clusters, 12, [&] { cancel.throwIfStopped(); });
  const std::size_t clusters = h.centroids.size() / dimension;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points, 256), [&](const tbb::blocked_range<std::size_t>& block) {
    std::vector<float> own(dimension + 1);
    for (std::size_t n = block.begin(); n != block.end(); ++n) {
      if (cancel.stop()) return;
      histogram(runs, n, own.data());
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t c = 0; c < clusters; ++c) {
        // Partial distance: stop summing once this centroid cannot win.
        const float* centre = &h.centroids[c * dimension];
        float d = 0.f;
        for (std::size_t e = 0; e < dimension && d < best; ++e) d += (own[e] - centre[e]) * (own[e] - centre[e]);
        if (d < best) best = d, h.cluster[n] = std::uint32_t(c);
      }
    }
  });
  cancel.throwIfStopped();
  return h;
}

int LocalHistograms::clusterCount() const {
  const int dimension = layers * bins;
  if (dimension <= 0) return 0;
  return clustered() ? int(centroids.size()) / dimension : int(histograms.size() / std::size_t(dimension));
}

std::vector<float> LocalHistograms::visibilityTable(const TransferFunctionTable& table) const {
  std::vector<float> binOpacity;
  for (float v : binValue) binOpacity.push_back(correctedOpacity(table.lookup(v).a, float(layerThicknessMm)));
  const int rows = clusterCount();
  std::vector<float> visibility(std::size_t(rows), 1.f);
  const std::size_t dimension = std::size_t(layers * bins);
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 4096), [&](const tbb::blocked_range<int>& block) {
    for (int c = block.begin(); c != block.end(); ++c) {
      float worst = 0.f;
      for (int l = 0; l < layers; ++l) {
        float opacity = 0.f;
        if (clustered()) {
          const float* f = &centroids[std::size_t(c) * dimension + std::size_t(l * bins)];
          for (int b = 0; b < bins; ++b) opacity += f[b] * binOpacity[std::size_t(b)];
        } else if (bins % 8 == 0) {
          // Eight partial sums side by side (one per lane: the compiler may vectorise them
          // without reordering a sum), added at the end. Profile (callgrind of the AO frame):
          // the single running sum was 420 M instructions, ten a bin, scalar.
          const std::uint8_t* f = &histograms[std::size_t(c) * dimension + std::size_t(l * bins)];
          float lanes[8] = {};
          for (int b0 = 0; b0 < bins; b0 += 8)
            for (int q = 0; q < 8; ++q) lanes[q] += float(f[b0 + q]) * binOpacity[std::size_t(b0 + q)];
          opacity = (((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]))) * (1.f / 255.f);
        } else {
          const std::uint8_t* f = &histograms[std::size_t(c) * dimension + std::size_t(l * bins)];
          for (int b = 0; b < bins; ++b) opacity += float(f[b]) * binOpacity[std::size_t(b)];
          opacity *= 1.f / 255.f;
        }
        worst = std::max(worst, opacity);
      }
      visibility[std::size_t(c)] = std::clamp(1.f - worst, 0.f, 1.f);
    }
  });
  return visibility;
}

float LocalHistograms::visibility(const glm::vec3& volumeIndex, const std::vector<float>& table) const {
  return trilinearGrid(size, volumeIndex * volumeToGrid, [&](int i, int j, int k) {
    const std::size_t n = gridIndex(size, i, j, k);
    return table[clustered() ? cluster[n] : n];
  });
}

#define TV_INSTANTIATE(T) template LocalHistograms LocalHistograms::build<T>(const Image<T>&, const AmbientOcclusionSettings&, ProgressReporter&);
TV_FOR_EACH_VOXEL_TYPE(TV_INSTANTIATE)
#undef TV_INSTANTIATE

} // namespace tv
