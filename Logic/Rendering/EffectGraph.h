#pragma once
/// Builds auxiliary structures only when a requested effect needs them, and keeps each
/// until one of the inputs it depends on changes. Each structure sits in a generic slot:
/// a name, a key (what it depends on: the volume, maybe the transfer function, settings
/// numbers), a builder, and its stats (builds, bytes). The shared structures have named
/// accessors below: the TF table and gradient volume depend on (volume, TF); the normal
/// volume and brick min/max on the volume; brick classes on both. A model's descriptor
/// declares its own (light volume, SH volume, AO histograms, ...) through cached(). Moving
/// the camera builds nothing (a key holds no camera). Counters tell tests and the bench what
/// was built.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/Shading/NormalShading.h"

#include <map>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace tv {

class EffectGraph {
public:
  /// Builds per slot name, under the names each slot pushes onto `built`.
  struct Counters {
    int tableBuilds = 0, gradientBuilds = 0, normalBuilds = 0, brickBuilds = 0, brickClassBuilds = 0, cellOccupancyBuilds = 0, lightVolumeBuilds = 0, shVolumeBuilds = 0, aoHistogramBuilds = 0,
        aoTableBuilds = 0;
  };

  struct VolumeKey {
    const void* voxels = nullptr;
    std::size_t count = 0;
    std::uint64_t version = 0;
    bool operator==(const VolumeKey& o) const { return voxels == o.voxels && count == o.count && version == o.version; }
  };
  /// What a slot's value depends on: it is rebuilt when any part differs from the last build.
  struct Key {
    VolumeKey volume;
    std::uint64_t transferFunction = 0; ///< 0 when the value does not depend on the TF
    std::vector<double> parameters;     ///< settings, light direction, builds of another slot, ...
    bool operator==(const Key& o) const {
      return volume == o.volume && transferFunction == o.transferFunction && parameters == o.parameters;
    }
  };
  /// A key on the request's volume, and on its transfer function when `withTransferFunction`.
  static Key keyOf(const RenderRequest& r, bool withTransferFunction, std::vector<double> parameters = {});

  /// The slot `name`'s value: kept while `key` matches its last build, else built by
  /// `build()` (returning T by value), counted, its bytes noted (`bytes(value)`) and `name`
  /// pushed onto `built`. A name holds one type.
  template <typename T, typename Build, typename Bytes>
  const T& cached(const std::string& name, const Key& key, std::vector<std::string>& built, Build&& build, Bytes&& bytes);

  const TransferFunctionTable& table(const RenderRequest& r, std::vector<std::string>& built);
  const GradientVolume& gradients(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on the volume only: a TF change keeps it.
  const NormalVolume& normals(const RenderRequest& r, std::vector<std::string>& built);
  const BrickMinMax& bricks(const RenderRequest& r, std::vector<std::string>& built);
  const std::vector<std::uint8_t>& brickClasses(const RenderRequest& r, std::vector<std::string>& built);
  /// visibleReach of the brick classes (the ray caster's leaps through visible bricks).
  const std::vector<std::uint8_t>& brickReach(const RenderRequest& r, std::vector<std::string>& built);
  /// Depends on (volume, TF).
  const CellOccupancy& cellOccupancy(const RenderRequest& r, std::vector<std::string>& built);

  /// Builds so far of the slot `name` (0 when it was never asked for).
  int builds(const std::string& name) const;
  /// Bytes held by the cached structures.
  std::size_t cachedBytes() const;
  /// Whether the caster should read cached gradients (memory permitting) or compute them.
  bool useCachedGradients(const RenderRequest& r) const;
  /// The same for the normal volume (2 bytes per voxel).
  bool useCachedNormals(const RenderRequest& r) const;

  Counters counters() const;

  /// The progress a long build polls (silent when no ProgressScope is alive).
  ProgressReporter& progress() const { return progress_ ? *progress_ : silentProgress(); }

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
  struct SlotBase {
    virtual ~SlotBase() = default;
    Key key;
    int builds = 0;
    std::size_t bytes = 0;
  };
  template <typename T>
  struct Slot : SlotBase {
    std::unique_ptr<T> value;
  };
  std::map<std::string, std::unique_ptr<SlotBase>> slots_;
};

template <typename T, typename Build, typename Bytes>
const T& EffectGraph::cached(const std::string& name, const Key& key, std::vector<std::string>& built, Build&& build, Bytes&& bytes) {
  std::unique_ptr<SlotBase>& base = slots_[name];
  if (!base) base = std::make_unique<Slot<T>>();
  Slot<T>* slot = dynamic_cast<Slot<T>*>(base.get());
  if (!slot) throw std::logic_error("effect graph: slot " + name + " holds another type than " + typeid(T).name());
  if (!slot->value || !(slot->key == key)) {
    // The builder may fill other slots (std::map keeps `slot` valid); a throw (Cancelled)
    // leaves the slot empty, so the next frame builds again.
    slot->value.reset();
    slot->value = std::make_unique<T>(build());
    slot->key = key;
    slot->bytes = bytes(*slot->value);
    ++slot->builds;
    built.push_back(name);
  }
  return *slot->value;
}

} // namespace tv
