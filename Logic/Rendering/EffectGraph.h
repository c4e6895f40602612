#pragma once
/// Builds auxiliary structures only when a requested effect needs them, and keeps each
/// until one of the inputs it depends on changes: the TF table and gradient volume depend on
/// (volume, transfer function); the normal volume and brick min/max on the volume; brick
/// classes on both. Moving
/// the camera builds nothing. Counters tell tests and the bench what was built.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/Illumination/Auto/AutoModel.h"
#include "Rendering/Illumination/ShMaterials/ShMaterialsCache.h"
#include "Rendering/Illumination/ShadowVolume/LightVolume.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/Shading/NormalShading.h"

#include <memory>
#include <string>
#include <vector>

namespace tv {

class EffectGraph {
public:
  struct Counters {
    int tableBuilds = 0, gradientBuilds = 0, normalBuilds = 0, brickBuilds = 0, brickClassBuilds = 0, cellOccupancyBuilds = 0, lightVolumeBuilds = 0, shVolumeBuilds = 0, aoHistogramBuilds = 0,
        aoTableBuilds = 0;
  };

  const TransferFunctionTable& table(const RenderRequest& r, std::vector<std::string>& built);
  const GradientVolume& gradients(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on the volume only: a TF change keeps it.
  const NormalVolume& normals(const RenderRequest& r, std::vector<std::string>& built);
  const BrickMinMax& bricks(const RenderRequest& r, std::vector<std::string>& built);
  const std::vector<std::uint8_t>& brickClasses(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on (volume, TF).
  const CellOccupancy& cellOccupancy(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on (volume, TF, the first light's direction in the scene, settings).
  const LightVolume& lightVolume(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on (volume, TF, bands, samples, scale, ray length); never on the light.
  const ShVolume& shVolume(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on (volume, radius, layers, bins, clusters, scale); never on the TF.
  const LocalHistograms& aoHistograms(const RenderRequest& r, std::vector<std::string>& built);
  /// Per-cluster visibility: depends on the histograms and the TF; all a TF change redoes.
  const std::vector<float>& aoTable(const RenderRequest& r, std::vector<std::string>& built);
  /// What Auto decides on; depends on (volume, TF).
  const VolumeTraits& traits(const RenderRequest& r, std::vector<std::string>& built);
  /// Bytes held by the cached structures.
  std::size_t cachedBytes() const;
  /// Whether the caster should read cached gradients (memory permitting) or compute them.
  bool useCachedGradients(const RenderRequest& r) const;
  /// The same for the normal volume (2 bytes per voxel).
  bool useCachedNormals(const RenderRequest& r) const;

  const Counters& counters() const { return counters_; }
  /// The sh-materials model's structures, with their own keys and counters.
  ShMaterialsCache& shMaterials() { return shMaterials_; }

  /// While it lives, long builds (the SH volume, the light volume, the AO histograms) poll
  /// `progress` and stop with tv::Cancelled.
  class ProgressScope {
  public:
    ProgressScope(EffectGraph& graph, ProgressReporter& progress) : graph_(graph) { graph_.progress_ = &progress; }
    ~ProgressScope() { graph_.progress_ = nullptr; }
    ProgressScope(const ProgressScope&) = delete;
    ProgressScope& operator=(const ProgressScope&) = delete;

  private:
    EffectGraph& graph_;
  };

private:
  ProgressReporter* progress_ = nullptr;
  struct VolumeKey {
    const void* voxels = nullptr;
    std::size_t count = 0;
    std::uint64_t version = 0;
    bool operator==(const VolumeKey& o) const { return voxels == o.voxels && count == o.count && version == o.version; }
  };
  static VolumeKey keyOf(const RenderRequest& r);

  template <typename T>
  struct Slot {
    VolumeKey volume;
    std::uint64_t tf = 0;
    int parameter = 0;
    std::unique_ptr<T> value;
  };
  Slot<TransferFunctionTable> table_;
  Slot<GradientVolume> gradients_;
  Slot<NormalVolume> normals_;
  Slot<BrickMinMax> bricks_;
  Slot<std::vector<std::uint8_t>> brickClasses_;
  Slot<CellOccupancy> cellOccupancy_;
  Slot<LightVolume> lightVolume_;
  Slot<ShVolume> shVolume_;
  SphericalHarmonicsSettings shSettings_;
  Slot<LocalHistograms> aoHistograms_;
  AmbientOcclusionSettings aoSettings_;
  Slot<std::vector<float>> aoTable_;
  Slot<VolumeTraits> traits_; ///< `parameter`: the histogram build it belongs to
  glm::dvec3 lightDirection_{0.0};
  ShadowVolumeSettings lightSettings_;
  Counters counters_;
  ShMaterialsCache shMaterials_;
};

} // namespace tv
