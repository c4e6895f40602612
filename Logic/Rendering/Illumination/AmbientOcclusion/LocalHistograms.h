#pragma once
/// Dynamic ambient occlusion (Ropinski et al. 2008; thesis 3.3.2). Once per volume: for each
/// point of a grid coarser than the volume, the histograms of the voxel values in concentric
/// layers of its neighbourhood (within a radius), clustered by k-means; each point keeps its
/// cluster. Per transfer function: a table of one visibility per cluster - all a TF change
/// recomputes.
///
/// Visibility of a point: 1 - max over layers of the layer's opacity, the layer's opacity
/// being the histogram-weighted opacity of crossing it (TF opacity per mm over the layer's
/// thickness). The maximum assumes the occluders of successive layers line up radially, as
/// the layers of a surface do: it is exact for an empty neighbourhood (1), a planar opaque
/// surface (1/2) and a closed opaque shell (0), and it never darkens a flat surface by its
/// layer count, as a product over layers would. A uniform fog is under-occluded (one layer's
/// worth); DESIGN-level trade-off recorded in the closing note.
#include "Core/Progress.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/TransferFunction.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tv {

struct LocalHistograms {
  std::array<int, 3> size{};
  glm::vec3 volumeToGrid{1.f}; ///< grid index = volume index * this
  int layers = 0, bins = 0;
  double layerThicknessMm = 0;
  std::vector<float> binValue;       ///< mean voxel value of each bin over the whole volume
  std::vector<std::uint32_t> cluster; ///< per grid point
  std::vector<float> centroids;      ///< per cluster: layers x bins fractions of the layer

  /// Polls `progress` once per grid point (the work item: one neighbourhood histogram), per
  /// 256 training candidates and per k-means iteration, and throws tv::Cancelled: a cancel
  /// costs at most the points in flight (one per thread) or one k-means pass.
  template <typename T>
  static LocalHistograms build(const Image<T>& volume, const AmbientOcclusionSettings& settings,
                               ProgressReporter& progress = silentProgress());
  int clusterCount() const { return layers * bins > 0 ? int(centroids.size()) / (layers * bins) : 0; }
  /// One visibility in [0, 1] per cluster for a transfer function.
  std::vector<float> visibilityTable(const TransferFunctionTable& table) const;
  /// Visibility at a volume-index point: trilinear over the grid of table[cluster].
  float visibility(const glm::vec3& volumeIndex, const std::vector<float>& table) const;
  std::size_t bytes() const {
    return cluster.size() * sizeof(std::uint32_t) + (centroids.size() + binValue.size()) * sizeof(float);
  }
};

} // namespace tv
