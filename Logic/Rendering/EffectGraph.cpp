#include "Rendering/EffectGraph.h"

#include "Core/MemoryLimits.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <utility>
#include <variant>

namespace tv {

EffectGraph::VolumeKey EffectGraph::keyOf(const RenderRequest& r) {
  return {volumeVoxels(r.volume), volumeVoxelCount(r.volume), r.volumeVersion};
}

const TransferFunctionTable& EffectGraph::table(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!table_.value || !(table_.volume == key) || table_.tf != tf) {
    const auto [lo, hi] = std::visit(
        [](auto* image) {
          const auto [a, b] = std::minmax_element(image->voxels.begin(), image->voxels.end());
          return std::pair<double, double>(double(*a), double(*b));
        },
        r.volume);
    table_.value = std::make_unique<TransferFunctionTable>(TransferFunctionTable::build(r.transferFunction, lo, hi));
    table_.volume = key;
    table_.tf = tf;
    ++counters_.tableBuilds;
    built.push_back("transfer-function-table");
  }
  return *table_.value;
}

const GradientVolume& EffectGraph::gradients(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!gradients_.value || !(gradients_.volume == key) || gradients_.tf != tf) {
    const TransferFunctionTable& t = table(r, built);
    gradients_.value = std::make_unique<GradientVolume>(std::visit([&](auto* image) { return GradientVolume::build(*image, t); }, r.volume));
    gradients_.volume = key;
    gradients_.tf = tf;
    ++counters_.gradientBuilds;
    built.push_back("gradient-volume");
  }
  return *gradients_.value;
}

const NormalVolume& EffectGraph::normals(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  if (!normals_.value || !(normals_.volume == key)) {
    normals_.value = std::make_unique<NormalVolume>(std::visit([&](auto* image) { return NormalVolume::build(*image); }, r.volume));
    normals_.volume = key;
    ++counters_.normalBuilds;
    built.push_back("normal-volume");
  }
  return *normals_.value;
}

const BrickMinMax& EffectGraph::bricks(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  if (!bricks_.value || !(bricks_.volume == key) || bricks_.parameter != r.rayCast.brickSize) {
    const int size = std::max(2, r.rayCast.brickSize);
    bricks_.value = std::make_unique<BrickMinMax>(std::visit([&](auto* image) { return BrickMinMax::build(*image, size); }, r.volume));
    bricks_.volume = key;
    bricks_.parameter = r.rayCast.brickSize;
    ++counters_.brickBuilds;
    built.push_back("brick-min-max");
  }
  return *bricks_.value;
}

const std::vector<std::uint8_t>& EffectGraph::brickClasses(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!brickClasses_.value || !(brickClasses_.volume == key) || brickClasses_.tf != tf ||
      brickClasses_.parameter != r.rayCast.brickSize) {
    const BrickMinMax& b = bricks(r, built);
    brickClasses_.value = std::make_unique<std::vector<std::uint8_t>>(classifyBricks(b, table(r, built)));
    brickClasses_.volume = key;
    brickClasses_.tf = tf;
    brickClasses_.parameter = r.rayCast.brickSize;
    ++counters_.brickClassBuilds;
    built.push_back("brick-classes");
  }
  return *brickClasses_.value;
}

const CellOccupancy& EffectGraph::cellOccupancy(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!cellOccupancy_.value || !(cellOccupancy_.volume == key) || cellOccupancy_.tf != tf) {
    const TransferFunctionTable& t = table(r, built);
    const BrickLookup lookup(&bricks(r, built), &brickClasses(r, built));
    cellOccupancy_.value =
        std::make_unique<CellOccupancy>(std::visit([&](auto* image) { return CellOccupancy::build(*image, t, &lookup); }, r.volume));
    cellOccupancy_.volume = key;
    cellOccupancy_.tf = tf;
    ++counters_.cellOccupancyBuilds;
    built.push_back("cell-occupancy");
  }
  return *cellOccupancy_.value;
}

const LightVolume& EffectGraph::lightVolume(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  const glm::dvec3 toLight = glm::dvec3(worldLights(r.lights, r.camera).at(0).toLight);
  const ShadowVolumeSettings& s = r.shadowVolume;
  const bool same = lightVolume_.value && lightVolume_.volume == key && lightVolume_.tf == tf &&
                    glm::length(toLight - lightDirection_) < 1e-9 && s.resolutionScale == lightSettings_.resolutionScale &&
                    s.coneAngleDeg == lightSettings_.coneAngleDeg && s.coneSamples == lightSettings_.coneSamples &&
                    s.scatteringColor == lightSettings_.scatteringColor;
  if (!same) {
    const TransferFunctionTable& t = table(r, built);
    const Geometry& g = *volumeGeometry(r.volume);
    const glm::dvec3 toLightIndex = IndexSpace::of(g).vector(toLight);
    lightVolume_.value = std::make_unique<LightVolume>(
        std::visit([&](auto* image) { return LightVolume::build(*image, t, toLightIndex, g, s, progress_ ? *progress_ : silentProgress()); }, r.volume));
    lightVolume_.volume = key;
    lightVolume_.tf = tf;
    lightDirection_ = toLight;
    lightSettings_ = s;
    ++counters_.lightVolumeBuilds;
    built.push_back("light-volume");
  }
  return *lightVolume_.value;
}

const ShVolume& EffectGraph::shVolume(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  const SphericalHarmonicsSettings& s = r.sphericalHarmonics;
  const bool same = shVolume_.value && shVolume_.volume == key && shVolume_.tf == tf && s.bands == shSettings_.bands &&
                    s.samples == shSettings_.samples && s.resolutionScale == shSettings_.resolutionScale &&
                    s.rayLengthMm == shSettings_.rayLengthMm;
  if (!same) {
    const TransferFunctionTable& t = table(r, built);
    const BrickLookup lookup(&bricks(r, built), &brickClasses(r, built));
    shVolume_.value =
        std::make_unique<ShVolume>(std::visit([&](auto* image) { return ShVolume::build(*image, t, lookup, s, progress_ ? *progress_ : silentProgress()); }, r.volume));
    shVolume_.volume = key;
    shVolume_.tf = tf;
    shSettings_ = s;
    ++counters_.shVolumeBuilds;
    built.push_back("sh-volume");
  }
  return *shVolume_.value;
}

const LocalHistograms& EffectGraph::aoHistograms(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const AmbientOcclusionSettings& s = r.ambientOcclusion;
  const bool same = aoHistograms_.value && aoHistograms_.volume == key && s.radiusMm == aoSettings_.radiusMm &&
                    s.layers == aoSettings_.layers && s.bins == aoSettings_.bins && s.clusters == aoSettings_.clusters &&
                    s.resolutionScale == aoSettings_.resolutionScale;
  if (!same) {
    aoHistograms_.value = std::make_unique<LocalHistograms>(std::visit([&](auto* image) { return LocalHistograms::build(*image, s, progress_ ? *progress_ : silentProgress()); }, r.volume));
    aoHistograms_.volume = key;
    aoSettings_ = s;
    ++counters_.aoHistogramBuilds;
    built.push_back("ao-histograms");
  }
  return *aoHistograms_.value;
}

const std::vector<float>& EffectGraph::aoTable(const RenderRequest& r, std::vector<std::string>& built) {
  const LocalHistograms& histograms = aoHistograms(r, built);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!aoTable_.value || aoTable_.tf != tf || aoTable_.parameter != counters_.aoHistogramBuilds) {
    aoTable_.value = std::make_unique<std::vector<float>>(histograms.visibilityTable(table(r, built)));
    aoTable_.tf = tf;
    aoTable_.parameter = counters_.aoHistogramBuilds;
    ++counters_.aoTableBuilds;
    built.push_back("ao-table");
  }
  return *aoTable_.value;
}

const VolumeTraits& EffectGraph::traits(const RenderRequest& r, std::vector<std::string>& built) {
  const VolumeKey key = keyOf(r);
  const std::uint64_t tf = r.transferFunction.fingerprint();
  if (!traits_.value || !(traits_.volume == key) || traits_.tf != tf) {
    const TransferFunctionTable& t = table(r, built);
    traits_.value = std::make_unique<VolumeTraits>(std::visit([&](auto* image) { return VolumeTraits::of(*image, t); }, r.volume));
    traits_.volume = key;
    traits_.tf = tf;
    built.push_back("volume-traits");
  }
  return *traits_.value;
}

std::size_t EffectGraph::cachedBytes() const {
  std::size_t bytes = 0;
  if (table_.value) bytes += table_.value->entries.size() * sizeof(glm::vec4);
  if (gradients_.value) bytes += gradients_.value->gradients.size() * sizeof(glm::vec3);
  if (normals_.value) bytes += normals_.value->codes.size() * sizeof(std::uint16_t);
  if (bricks_.value) bytes += 2 * bricks_.value->minimum.size() * sizeof(float);
  if (brickClasses_.value) bytes += brickClasses_.value->size();
  if (cellOccupancy_.value) bytes += cellOccupancy_.value->bits.size() * sizeof(std::uint64_t);
  if (lightVolume_.value) bytes += lightVolume_.value->light.size() * sizeof(glm::vec3);
  if (shVolume_.value) bytes += shVolume_.value->bytes();
  if (aoHistograms_.value) bytes += aoHistograms_.value->bytes();
  if (aoTable_.value) bytes += aoTable_.value->size() * sizeof(float);
  bytes += shMaterials_.bytes();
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
