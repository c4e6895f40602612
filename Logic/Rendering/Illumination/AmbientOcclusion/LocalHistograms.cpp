#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/VolumeSampler.h"
#include "Rendering/VolumeRef.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

namespace tv {

namespace {

struct Offset {
  std::ptrdiff_t linear; ///< grid-index offset (valid for points whose whole box is inside)
  int di, dj, dk, layer;
};

/// Every grid offset within the radius (the centre excluded), each with its layer; a fixed
/// pseudo-random subset of `limit` when there are more (radii of many grid spacings: the
/// same subset at every point, so neighbouring histograms stay consistent). Why by hand:
/// ITK's neighbourhood iterators visit a box, not shells.
std::vector<Offset> neighbourhood(const std::array<int, 3>& size, const glm::dvec3& spacingMm, double radiusMm, int layers,
                                  std::size_t limit, glm::ivec3& reach) {
  std::vector<Offset> all;
  reach = glm::ivec3(0);
  if (!(radiusMm > 0) || layers < 1) return all;
  for (int a = 0; a < 3; ++a) reach[a] = std::min(size[std::size_t(a)] - 1, int(std::floor(radiusMm / spacingMm[a])));
  for (int k = -reach.z; k <= reach.z; ++k)
    for (int j = -reach.y; j <= reach.y; ++j)
      for (int i = -reach.x; i <= reach.x; ++i) {
        const double d = glm::length(glm::dvec3(i, j, k) * spacingMm);
        if (d == 0.0 || d > radiusMm) continue;
        const std::ptrdiff_t linear = std::ptrdiff_t(i) + std::ptrdiff_t(size[0]) * (std::ptrdiff_t(j) + std::ptrdiff_t(size[1]) * k);
        all.push_back({linear, i, j, k, std::min(layers - 1, int(d / (radiusMm / layers)))});
      }
  if (all.size() > limit) {
    std::mt19937_64 engine(7);
    std::shuffle(all.begin(), all.end(), engine);
    all.resize(limit);
  }
  return all;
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

/// Cancel for parallel loops: the first "yes" of the reporter is remembered, so each worker
/// asks once per item until then and never again after it.
class CancelLatch {
public:
  explicit CancelLatch(ProgressReporter& progress) : progress_(progress) {}
  bool stop() {
    if (stopped_.load(std::memory_order_relaxed)) return true;
    if (!progress_.cancelRequested()) return false;
    stopped_.store(true);
    return true;
  }
  void throwIfStopped() {
    if (stop()) throw Cancelled();
  }

private:
  ProgressReporter& progress_;
  std::atomic<bool> stopped_{false};
};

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
  //    fraction: the weight of the next node).
  std::vector<float> value(points), position(points);
  const VolumeSampler<T> sampler(volume);
  const int nx = int(g.size[0]), ny = int(g.size[1]), nz = int(g.size[2]);
  tbb::parallel_for(0, gs[2], [&](int gk) {
    if (cancel.stop()) return;
    for (int gj = 0; gj < gs[1]; ++gj)
      for (int gi = 0; gi < gs[0]; ++gi) {
        const glm::dvec3 c = glm::dvec3(gi, gj, gk) / glm::dvec3(h.volumeToGrid), half = 0.5 / glm::dvec3(h.volumeToGrid);
        const int i0 = std::max(0, int(std::ceil(c.x - half.x))), i1 = std::min(nx - 1, int(std::floor(c.x + half.x)));
        const int j0 = std::max(0, int(std::ceil(c.y - half.y))), j1 = std::min(ny - 1, int(std::floor(c.y + half.y)));
        const int k0 = std::max(0, int(std::ceil(c.z - half.z))), k1 = std::min(nz - 1, int(std::floor(c.z + half.z)));
        double sum = 0;
        int count = 0;
        for (int k = k0; k <= k1; ++k)
          for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) sum += double(sampler.at(i, j, k)), ++count;
        const std::size_t n = gridIndex(gs, gi, gj, gk);
        value[n] = float(count ? sum / count : lo);
        position[n] = float(std::clamp((double(value[n]) - lo) / range * (h.bins - 1), 0.0, double(h.bins - 1)));
      }
  });
  cancel.throwIfStopped();

  // 2. Points whose whole neighbourhood box holds one value (air, uniform tissue) need no
  //    loop over it: a separable running min and max over the box. "One value" within 1 % of
  //    a node spacing (scanner noise in the air): the layers' opacities then err by at most
  //    1 % of the TF's opacity change between two nodes.
  glm::ivec3 reach;
  const std::vector<Offset> offsets = neighbourhood(gs, gridSpacing, s.radiusMm, h.layers, 1024, reach);
  std::vector<float> weight(std::size_t(h.layers), 0.f);
  for (const Offset& o : offsets) weight[std::size_t(o.layer)] += 1.f;
  for (float& w : weight) w = w > 0 ? 1.f / w : 0.f;
  // Profile (perf, tv_slice_model_benchmark Build/ambient_occlusion, issue 20): these passes
  // were ~6 % of the build, most of it a division and a modulo per point to find its row;
  // they now run row by row (and swap buffers instead of copying them).
  std::vector<float> lowBox = value, highBox = value, lowIn(points), highIn(points);
  for (int a = 0; a < 3; ++a) {
    if (reach[a] == 0) continue;
    const std::ptrdiff_t stride = a == 0 ? 1 : a == 1 ? gs[0] : std::ptrdiff_t(gs[0]) * gs[1];
    lowIn.swap(lowBox), highIn.swap(highBox);
    tbb::parallel_for(0, gs[2], [&](int gk) {
      for (int gj = 0; gj < gs[1]; ++gj) {
        const std::size_t row = gridIndex(gs, 0, gj, gk);
        for (int gi = 0; gi < gs[0]; ++gi) {
          const std::size_t n = row + std::size_t(gi);
          const int at = a == 0 ? gi : a == 1 ? gj : gk;
          float l = lowIn[n], u = highIn[n];
          for (int d = std::max(-reach[a], -at); d <= std::min(reach[a], gs[std::size_t(a)] - 1 - at); ++d) {
            l = std::min(l, lowIn[std::size_t(std::ptrdiff_t(n) + d * stride)]);
            u = std::max(u, highIn[std::size_t(std::ptrdiff_t(n) + d * stride)]);
          }
          lowBox[n] = l, highBox[n] = u;
        }
      }
    });
  }

  // 3. The histogram of grid point n, as fractions of each layer (outside the grid counts
  //    as empty space).
  const std::size_t dimension = std::size_t(h.layers * h.bins);
  const int bins = h.bins;
  const float uniformTolerance = float(0.01 * range / (h.bins - 1));
  // Offsets by layer (each layer's weight applied once at the end) and by address.
  std::vector<Offset> sorted = offsets;
  std::sort(sorted.begin(), sorted.end(), [](const Offset& a, const Offset& b) { return a.layer != b.layer ? a.layer < b.layer : a.linear < b.linear; });
  // `out` holds dimension + 1 floats: a value at the last node adds its zero weight to the
  // next one, which may be the pad.
  // The node below each point's value and the next node's weight, split once per point
  // instead of once per neighbour that reads it (two conversions per read in the hot loop).
  std::vector<std::int32_t> lowerBin(points);
  std::vector<float> upperWeight(points);
  for (std::size_t n = 0; n < points; ++n) {
    lowerBin[n] = int(position[n]);
    upperWeight[n] = position[n] - float(lowerBin[n]);
  }
  auto histogram = [&](std::size_t n, float* out) {
    thread_local std::vector<float> scratch;
    scratch.resize(std::size_t(4 * (bins + 1)));
    std::fill(out, out + dimension + 1, 0.f);
    const int gi = int(n % std::size_t(gs[0])), gj = int((n / std::size_t(gs[0])) % std::size_t(gs[1])),
              gk = int(n / (std::size_t(gs[0]) * std::size_t(gs[1])));
    const bool interior = gi >= reach.x && gj >= reach.y && gk >= reach.z && gi < gs[0] - reach.x && gj < gs[1] - reach.y &&
                          gk < gs[2] - reach.z;
    if (interior && highBox[n] - lowBox[n] <= uniformTolerance) {
      const int b = int(position[n]);
      const float f = position[n] - float(b);
      for (int l = 0; l < h.layers; ++l)
        if (weight[std::size_t(l)] > 0) {
          out[std::size_t(l * bins + b)] += 1.f - f;
          out[std::size_t(l * bins + b + 1)] += f;
        }
      return;
    }
    const std::int32_t* binAt = lowerBin.data() + n;
    const float* weightAt = upperWeight.data() + n;
    for (std::size_t o = 0; o < sorted.size();) {
      const int layer = sorted[o].layer;
      float* histogramOfLayer = out + std::size_t(layer * bins);
      std::size_t end = o;
      while (end < sorted.size() && sorted[end].layer == layer) ++end;
      if (interior) {
        // The hot loop: no bounds to check, and four partial histograms in turn - neighbours
        // mostly fall in the same bin, and one histogram would chain every add on the last.
        float* partial = scratch.data();
        std::fill(partial, partial + 4 * (bins + 1), 0.f);
        for (; o + 4 <= end; o += 4)
          for (int lane = 0; lane < 4; ++lane) {
            const std::ptrdiff_t linear = sorted[o + std::size_t(lane)].linear;
            const int b = binAt[linear];
            const float f = weightAt[linear];
            float* copy = partial + lane * (bins + 1);
            copy[b] += 1.f - f;
            copy[b + 1] += f;
          }
        for (; o < end; ++o) {
          const int b = binAt[sorted[o].linear];
          const float f = weightAt[sorted[o].linear];
          partial[b] += 1.f - f;
          partial[b + 1] += f;
        }
        for (int b = 0; b <= bins; ++b)
          histogramOfLayer[b] += partial[b] + partial[bins + 1 + b] + partial[2 * (bins + 1) + b] + partial[3 * (bins + 1) + b];
      } else {
        for (; o < end; ++o) {
          const int i = gi + sorted[o].di, j = gj + sorted[o].dj, k = gk + sorted[o].dk;
          if (i < 0 || j < 0 || k < 0 || i >= gs[0] || j >= gs[1] || k >= gs[2]) continue;
          const float x = position[gridIndex(gs, i, j, k)];
          const int b = int(x);
          const float f = x - float(b);
          histogramOfLayer[b] += 1.f - f;
          histogramOfLayer[b + 1] += f;
        }
      }
      for (int b = 0; b < bins; ++b) histogramOfLayer[b] *= weight[std::size_t(layer)];
    }
  };

  if (s.clusters <= 0) { // one table row per point
    h.histograms.resize(points * dimension);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points, 256), [&](const tbb::blocked_range<std::size_t>& block) {
      std::vector<float> own(dimension + 1);
      for (std::size_t n = block.begin(); n != block.end(); ++n) {
        if (cancel.stop()) return;
        histogram(n, own.data());
        std::uint8_t* stored = &h.histograms[n * dimension];
        // Rounding carried along the bins: cumulative sums stay exact. The carry is a chain
        // of dependent operations per layer (~9 % of the build in perf, latency-bound): the
        // layers' chains run side by side, the same operations in the same order per layer.
        float carry[16] = {};
        for (int b = 0; b < bins; ++b)
          for (int l = 0; l < h.layers; ++l) {
            const float x = own[std::size_t(l * bins + b)] * 255.f + carry[l];
            const float q = float(int(std::clamp(x, 0.f, 255.f) + 0.5f)); // round half up (std::round is a libm call)
            carry[l] = x - q;
            stored[l * bins + b] = std::uint8_t(q);
          }
      }
    });
    cancel.throwIfStopped();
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
  std::vector<float> training, candidate(dimension + 1);
  std::size_t uniformKept = 0;
  for (std::size_t t = 0; t < order.size() && training.size() < wanted * dimension; ++t) {
    if (t % 256 == 0) cancel.throwIfStopped();
    const bool uniform = highBox[order[t]] - lowBox[order[t]] <= uniformTolerance;
    if (uniform && uniformKept >= uniformLimit) continue;
    histogram(order[t], candidate.data());
    uniformKept += uniform;
    training.insert(training.end(), candidate.begin(), candidate.begin() + std::ptrdiff_t(dimension));
  }
  h.centroids = kMeans(training, dimension, s.clusters, 12, [&] { cancel.throwIfStopped(); });
  const std::size_t clusters = h.centroids.size() / dimension;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points, 256), [&](const tbb::blocked_range<std::size_t>& block) {
    std::vector<float> own(dimension + 1);
    for (std::size_t n = block.begin(); n != block.end(); ++n) {
      if (cancel.stop()) return;
      histogram(n, own.data());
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
