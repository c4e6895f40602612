#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"

#include "Core/Error.h"
#include "Rendering/Compositing.h"
#include "Rendering/GridInterpolation.h"
#include "Rendering/VolumeSampler.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>

namespace tv {

namespace {

struct Offset {
  int di, dj, dk, layer;
};

/// Voxel offsets within the radius (the centre excluded), each with its layer; at most
/// `limit` of them, a fixed pseudo-random subset when the sphere holds more. Why by hand:
/// ITK's neighbourhood iterators visit a box, not shells, and would visit every voxel.
std::vector<Offset> neighbourhood(const Geometry& g, double radiusMm, int layers, std::size_t limit) {
  std::vector<Offset> all;
  if (!(radiusMm > 0) || layers < 1) return all;
  const int ri = int(std::floor(radiusMm / g.spacing[0])), rj = int(std::floor(radiusMm / g.spacing[1])),
            rk = int(std::floor(radiusMm / g.spacing[2]));
  for (int k = -rk; k <= rk; ++k)
    for (int j = -rj; j <= rj; ++j)
      for (int i = -ri; i <= ri; ++i) {
        const double d = glm::length(glm::dvec3(i * g.spacing[0], j * g.spacing[1], k * g.spacing[2]));
        if (d == 0.0 || d > radiusMm) continue;
        all.push_back({i, j, k, std::min(layers - 1, int(d / (radiusMm / layers)))});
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
  for (int a = 0; a < 3; ++a) {
    const int n = int(g.size[std::size_t(a)]);
    h.size[std::size_t(a)] = std::max(2, int(std::lround((n - 1) * std::clamp(s.resolutionScale, 0.01, 1.0))) + 1);
    h.volumeToGrid[a] = n > 1 ? float(h.size[std::size_t(a)] - 1) / float(n - 1) : 1.f;
  }
  // Bins over the volume's range, each represented by the mean of its voxels (exact for
  // volumes of a few distinct values, such as masks).
  const auto [lowest, highest] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
  const double lo = double(*lowest), range = std::max(1e-12, double(*highest) - lo);
  auto binOf = [&](double v) { return std::min(h.bins - 1, int((v - lo) / range * h.bins)); };
  std::vector<double> sum(std::size_t(h.bins), 0.0);
  std::vector<std::size_t> count(std::size_t(h.bins), 0);
  for (const T& v : volume.voxels) {
    const int b = binOf(double(v));
    sum[std::size_t(b)] += double(v);
    ++count[std::size_t(b)];
  }
  for (int b = 0; b < h.bins; ++b)
    h.binValue.push_back(float(count[std::size_t(b)] ? sum[std::size_t(b)] / double(count[std::size_t(b)]) : lo + (b + 0.5) * range / h.bins));

  const std::vector<Offset> offsets = neighbourhood(g, s.radiusMm, h.layers, 400);
  std::vector<float> perLayer(std::size_t(h.layers), 0.f);
  for (const Offset& o : offsets) perLayer[std::size_t(o.layer)] += 1.f;
  const std::size_t dimension = std::size_t(h.layers * h.bins);
  const int nx = int(g.size[0]), ny = int(g.size[1]), nz = int(g.size[2]);
  const VolumeSampler<T> sampler(volume);
  // Histogram of grid point n, as fractions of each layer's offsets (outside the volume
  // counts as empty space).
  auto histogram = [&](std::size_t n, float* out) {
    std::fill(out, out + dimension, 0.f);
    const int gi = int(n % std::size_t(h.size[0])), gj = int((n / std::size_t(h.size[0])) % std::size_t(h.size[1])),
              gk = int(n / (std::size_t(h.size[0]) * std::size_t(h.size[1])));
    const int ci = int(std::lround(gi / h.volumeToGrid.x)), cj = int(std::lround(gj / h.volumeToGrid.y)),
              ck = int(std::lround(gk / h.volumeToGrid.z));
    for (const Offset& o : offsets) {
      const int i = ci + o.di, j = cj + o.dj, k = ck + o.dk;
      if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) continue;
      out[std::size_t(o.layer * h.bins + binOf(double(sampler.at(i, j, k))))] += 1.f / perLayer[std::size_t(o.layer)];
    }
  };
  const std::size_t points = std::size_t(h.size[0]) * std::size_t(h.size[1]) * std::size_t(h.size[2]);
  h.cluster.resize(points);
  if (s.clusters <= 0) { // one table row per point
    h.centroids.resize(points * dimension);
    tbb::parallel_for(std::size_t(0), points, [&](std::size_t n) {
      if (cancel.stop()) return;
      histogram(n, &h.centroids[n * dimension]);
      h.cluster[n] = std::uint32_t(n);
    });
    cancel.throwIfStopped();
    return h;
  }
  // Train on a fixed pseudo-random subset (a regular stride would alias with the grid's
  // rows) of at most 20,000 points, then assign every point. Most points of a scan lie in
  // air or inside tissue, where every layer holds one bin; those would take most clusters,
  // so the subset keeps at most 5 % of them and fills the rest with mixed neighbourhoods -
  // the surfaces that are actually seen.
  std::vector<std::size_t> order(points);
  for (std::size_t n = 0; n < points; ++n) order[n] = n;
  std::mt19937_64 engine(5);
  std::shuffle(order.begin(), order.end(), engine);
  const std::size_t wanted = std::min<std::size_t>(points, 20000), uniformLimit = std::max<std::size_t>(1, wanted / 20);
  std::vector<float> training, candidate(dimension);
  std::size_t uniformKept = 0;
  for (std::size_t t = 0; t < order.size() && training.size() < wanted * dimension; ++t) {
    if (t % 256 == 0) cancel.throwIfStopped();
    histogram(order[t], candidate.data());
    bool uniform = true;
    for (int l = 0; l < h.layers && uniform; ++l)
      uniform = *std::max_element(candidate.begin() + l * h.bins, candidate.begin() + (l + 1) * h.bins) > 0.98f;
    if (uniform && uniformKept >= uniformLimit) continue;
    uniformKept += uniform;
    training.insert(training.end(), candidate.begin(), candidate.end());
  }
  h.centroids = kMeans(training, dimension, s.clusters, 12, [&] { cancel.throwIfStopped(); });
  const std::size_t clusters = h.centroids.size() / dimension;
  tbb::parallel_for(std::size_t(0), points, [&](std::size_t n) {
    if (cancel.stop()) return;
    std::vector<float> own(dimension);
    histogram(n, own.data());
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t c = 0; c < clusters; ++c) {
      // Partial distance: stop summing once this centroid cannot win.
      const float* centre = &h.centroids[c * dimension];
      float d = 0.f;
      for (std::size_t e = 0; e < dimension && d < best; ++e) d += (own[e] - centre[e]) * (own[e] - centre[e]);
      if (d < best) best = d, h.cluster[n] = std::uint32_t(c);
    }
  });
  cancel.throwIfStopped();
  return h;
}

std::vector<float> LocalHistograms::visibilityTable(const TransferFunctionTable& table) const {
  std::vector<float> binOpacity;
  for (float v : binValue) binOpacity.push_back(correctedOpacity(table.lookup(v).a, float(layerThicknessMm)));
  const int clusters = clusterCount();
  std::vector<float> visibility(std::size_t(clusters), 1.f);
  for (int c = 0; c < clusters; ++c) {
    float worst = 0.f;
    for (int l = 0; l < layers; ++l) {
      float opacity = 0.f;
      for (int b = 0; b < bins; ++b) opacity += centroids[std::size_t((c * layers + l) * bins + b)] * binOpacity[std::size_t(b)];
      worst = std::max(worst, opacity);
    }
    visibility[std::size_t(c)] = std::clamp(1.f - worst, 0.f, 1.f);
  }
  return visibility;
}

float LocalHistograms::visibility(const glm::vec3& volumeIndex, const std::vector<float>& table) const {
  return trilinearGrid(size, volumeIndex * volumeToGrid, [&](int i, int j, int k) { return table[cluster[gridIndex(size, i, j, k)]]; });
}

#define TV_INSTANTIATE(T) template LocalHistograms LocalHistograms::build<T>(const Image<T>&, const AmbientOcclusionSettings&, ProgressReporter&);
TV_INSTANTIATE(float)
TV_INSTANTIATE(std::uint8_t)
TV_INSTANTIATE(std::uint16_t)
TV_INSTANTIATE(std::int16_t)
#undef TV_INSTANTIATE

} // namespace tv
