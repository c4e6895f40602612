#pragma once
/// Dynamic ambient occlusion (Ropinski et al. 2008; thesis 3.3.2). Once per volume: for each
/// point of a grid coarser than the volume, the histograms of the values in concentric
/// layers of its neighbourhood (within a radius). Per transfer function: one visibility per
/// grid point (or per k-means cluster of histograms, when `clusters` > 0) - all a TF change
/// recomputes.
///
/// Histograms (issue 21: they now converge to the brute-force reference of
/// Rendering/Reference instead of banding): the volume is box-filtered onto the grid, every
/// grid point within the radius counts (no random subset), and a value is split linearly
/// between the two nearest of `bins` nodes spread evenly over the volume's range (the first
/// node is the minimum, the last the maximum), so a histogram - and the occlusion - varies
/// continuously as a surface moves past the grid. Stored per point as bytes (1/255 of a
/// layer, rounding carried from bin to bin so the cumulative sums stay exact to 1/510: the
/// opacity sum then errs by at most 1/510 times the opacity's variation over the range).
/// The former default, 128 k-means clusters, quantised the visibility of a smooth surface
/// into rings and gave cavities their cluster's darker visibility.
///
/// Visibility of a point: 1 - max over layers of the layer's opacity, the layer's opacity
/// being the histogram-weighted opacity of crossing it (TF opacity per mm, linear between the
/// nodes, over the layer's thickness). The maximum assumes the occluders of successive layers
/// line up radially, as the layers of a surface do: it is exact for an empty neighbourhood
/// (1), a planar opaque surface (1/2) and a closed opaque shell (0), and it never darkens a
/// flat surface by its layer count, as a product over layers would. A uniform fog is
/// under-occluded (one layer's worth).
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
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
  std::vector<float> binValue;             ///< the value of each node
  /// unclustered: per point, layers x bins in 1/255 of the layer (huge pages: every byte is written once)
  std::vector<std::uint8_t, ZeroPageAllocator<std::uint8_t>> histograms;
  std::vector<std::uint32_t> cluster;      ///< clustered: per point
  std::vector<float> centroids;            ///< clustered: per cluster, layers x bins fractions of the layer

  /// Polls `progress` once per 256 grid points (the work item: their neighbourhood histograms), per
  /// 256 training candidates and per k-means iteration, and throws tv::Cancelled: a cancel
  /// costs at most the points in flight (one per thread) or one k-means pass.
  template <typename T>
  static LocalHistograms build(const Image<T>& volume, const AmbientOcclusionSettings& settings,
                               ProgressReporter& progress = silentProgress());
  bool clustered() const { return !cluster.empty(); }
  /// Rows of the visibility table: clusters, or grid points when unclustered.
  int clusterCount() const;
  /// One visibility in [0, 1] per row for a transfer function.
  std::vector<float> visibilityTable(const TransferFunctionTable& table) const;
  /// Visibility at a volume-index point: trilinear over the grid of the table's rows.
  float visibility(const glm::vec3& volumeIndex, const std::vector<float>& table) const;
  std::size_t bytes() const {
    return histograms.size() + cluster.size() * sizeof(std::uint32_t) + (centroids.size() + binValue.size()) * sizeof(float);
  }
};

} // namespace tv
