#include "Rendering/EffectGraph.h"

#include "Core/MemoryLimits.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <utility>
#include <variant>

namespace tv {

namespace {

/// The smallest and largest voxel: blocks in parallel, each with eight independent running
/// extremes (std::minmax_element's chain of compares was 10 ms of a 190 ms SH build, perf).
template <typename T>
std::pair<double, double> valueRange(const std::vector<T>& v) {
  if (v.empty()) return {0.0, 0.0};
  using Range = std::pair<T, T>;
  const Range all = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, v.size(), std::size_t(1) << 16), Range(v[0], v[0]),
      [&](const tbb::blocked_range<std::size_t>& block, Range range) {
        T lo[8], hi[8];
        std::fill(lo, lo + 8, range.first);
        std::fill(hi, hi + 8, range.second);
        std::size_t n = block.begin();
        for (; n + 8 <= block.end(); n += 8)
          for (int l = 0; l < 8; ++l) {
            lo[l] = v[n + std::size_t(l)] < lo[l] ? v[n + std::size_t(l)] : lo[l];
            hi[l] = hi[l] < v[n + std::size_t(l)] ? v[n + std::size_t(l)] : hi[l];
          }
        for (; n < block.end(); ++n) {
          lo[0] = v[n] < lo[0] ? v[n] : lo[0];
          hi[0] = hi[0] < v[n] ? v[n] : hi[0];
        }
        return Range(*std::min_element(lo, lo + 8), *std::max_element(hi, hi + 8));
      },
      [](const Range& a, const Range& b) { return Range(std::min(a.first, b.first), std::max(a.second, b.second)); });
  return {double(all.first), double(all.second)};
}

} // namespace

EffectGraph::Key EffectGraph::keyOf(const RenderRequest& r, bool withTransferFunction, std::vector<double> parameters) {
  return {{volumeVoxels(r.volume), volumeVoxelCount(r.volume), r.volumeVersion},
          withTransferFunction ? r.transferFunction.fingerprint() : 0,
          std::move(parameters)};
}

const TransferFunctionTable& EffectGraph::table(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<TransferFunctionTable>(
      "transfer-function-table", keyOf(r, true), built,
      [&] {
        const auto [lo, hi] = std::visit([](auto* image) { return valueRange(image->voxels); }, r.volume);
        return TransferFunctionTable::build(r.transferFunction, lo, hi);
      },
      [](const TransferFunctionTable& t) { return t.entries.size() * sizeof(glm::vec4); });
}

const GradientVolume& EffectGraph::gradients(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<GradientVolume>(
      "gradient-volume", keyOf(r, true), built,
      [&] {
        const TransferFunctionTable& t = table(r, built);
        // Only where a visible brick can read it (the bricks are wanted by every model that
        // skips empty space, under the same keys).
        const BrickLookup lookup(&bricks(r, built), &brickClasses(r, built));
        return std::visit([&](auto* image) { return GradientVolume::build(*image, t, &lookup); }, r.volume);
      },
      [](const GradientVolume& g) { return g.gradients.size() * sizeof(glm::vec3); });
}

const NormalVolume& EffectGraph::normals(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<NormalVolume>(
      "normal-volume", keyOf(r, false), built, [&] { return std::visit([&](auto* image) { return NormalVolume::build(*image); }, r.volume); },
      [](const NormalVolume& n) { return n.codes.size() * sizeof(std::uint16_t); });
}

const BrickMinMax& EffectGraph::bricks(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<BrickMinMax>(
      "brick-min-max", keyOf(r, false, {double(r.rayCast.brickSize)}), built,
      [&] {
        const int size = std::max(2, r.rayCast.brickSize);
        return std::visit([&](auto* image) { return BrickMinMax::build(*image, size); }, r.volume);
      },
      [](const BrickMinMax& b) { return 2 * b.minimum.size() * sizeof(float); });
}

const std::vector<std::uint8_t>& EffectGraph::brickClasses(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<std::vector<std::uint8_t>>(
      "brick-classes", keyOf(r, true, {double(r.rayCast.brickSize)}), built,
      [&] {
        const BrickMinMax& b = bricks(r, built);
        return classifyBricks(b, table(r, built));
      },
      [](const std::vector<std::uint8_t>& c) { return c.size(); });
}

const std::vector<std::uint8_t>& EffectGraph::brickReach(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<std::vector<std::uint8_t>>(
      "brick-reach", keyOf(r, true, {double(r.rayCast.brickSize)}), built,
      [&] { return visibleReach(bricks(r, built), brickClasses(r, built)); },
      [](const std::vector<std::uint8_t>& c) { return c.size(); });
}

const CellOccupancy& EffectGraph::cellOccupancy(const RenderRequest& r, std::vector<std::string>& built) {
  return cached<CellOccupancy>(
      "cell-occupancy", keyOf(r, true), built,
      [&] {
        const TransferFunctionTable& t = table(r, built);
        const BrickLookup lookup(&bricks(r, built), &brickClasses(r, built));
        return std::visit([&](auto* image) { return CellOccupancy::build(*image, t, &lookup); }, r.volume);
      },
      [](const CellOccupancy& c) { return c.bits.size() * sizeof(std::uint64_t); });
}

int EffectGraph::builds(const std::string& name) const {
  const auto it = slots_.find(name);
  return it == slots_.end() ? 0 : it->second->builds;
}

EffectGraph::Counters EffectGraph::counters() const {
  Counters c;
  c.tableBuilds = builds("transfer-function-table");
  c.gradientBuilds = builds("gradient-volume");
  c.normalBuilds = builds("normal-volume");
  c.brickBuilds = builds("brick-min-max");
  c.brickClassBuilds = builds("brick-classes");
  c.cellOccupancyBuilds = builds("cell-occupancy");
  c.lightVolumeBuilds = builds("light-volume");
  c.shVolumeBuilds = builds("sh-volume");
  c.aoHistogramBuilds = builds("ao-histograms");
  c.aoTableBuilds = builds("ao-table");
  return c;
}

std::size_t EffectGraph::cachedBytes() const {
  std::size_t bytes = 0;
  for (const auto& [name, slot] : slots_) bytes += slot->bytes;
  return bytes;
}

namespace {
/// Cache a per-voxel structure when it takes under a quarter of the memory available.
bool affordable(const RenderRequest& r, std::size_t bytesPerVoxel) {
  const std::size_t bytes = volumeVoxelCount(r.volume) * bytesPerVoxel;
  const std::size_t available = availableMemoryBytes();
  return available == 0 || bytes < available / 4;
}
} // namespace

bool EffectGraph::useCachedGradients(const RenderRequest& r) const { return affordable(r, sizeof(glm::vec3)); }

bool EffectGraph::useCachedNormals(const RenderRequest& r) const { return affordable(r, sizeof(std::uint16_t)); }

} // namespace tv
