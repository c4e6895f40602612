#pragma once
/// The neighbourhood of the dynamic-AO histograms (LocalHistograms.cpp) as runs along x, and
/// the histograms of grid points read from prefix histograms of the grid's rows: each run's
/// histogram is the difference of two entries of its row. Why by hand: ITK's neighbourhood
/// iterators and operators visit a box or filter with one kernel, not per-bin histograms over
/// concentric shells.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tv {

/// One grid offset of the neighbourhood and the layer (shell) it lies in.
struct NeighbourOffset {
  int di, dj, dk, layer;
};

/// Every grid offset within the radius (the centre excluded), each with its layer; `reach`:
/// the largest offset per axis.
std::vector<NeighbourOffset> neighbourhood(const std::array<int, 3>& size, const glm::dvec3& spacingMm, double radiusMm, int layers,
                                           glm::ivec3& reach);

/// A value's position among the nodes as the node below and the weight of the next, in 1/unit;
/// the last node's value counts as all of the next from the one below it (no bin past the last).
std::pair<int, std::uint32_t> splitBetweenNodes(float position, int bins, std::uint32_t unit);

/// Offsets [lo, hi] along x in the row (dj, dk), all in one layer.
struct NeighbourRun {
  int dj, dk, lo, hi, layer;
};

/// The neighbourhood histograms of grid points from prefix histograms of the grid's rows, for a
/// slab of planes at a time (bounded memory). A neighbour weighs `unit`, split between its two
/// nodes; the counts are integers, so every sum is exact whatever its order. The rows are
/// padded by the reach on every side (zero rows outside the grid, the row's first or last
/// prefix past its ends), so every point, at the border too, reads its runs at the same
/// offsets from its own entry.
class RunHistograms {
public:
  using Positions = std::vector<float, ZeroPageAllocator<float>>;
  /// `position`: per grid point, its value's position among the `bins` nodes.
  RunHistograms(const std::array<int, 3>& size, const glm::ivec3& reach, const std::vector<NeighbourOffset>& offsets, int layers, int bins,
                const Positions& position, int slabPlanes, std::uint32_t unit);
  /// Counts per layer: layer l's first slot at out[l * slots()].
  int slots() const { return slots_; }
  /// The counts of the nodes in each layer around grid point (i, j, k), in 1/unit; the point's
  /// plane must lie in the slab last prepared.
  void counts(int i, int j, int k, std::uint32_t* out) const;
  /// The prefix rows that points of planes [k0, k1) read (k1 - k0 <= the slab's planes).
  /// Polls `cancel` once per plane; a stopped prepare leaves the slab incomplete.
  void prepare(int k0, int k1, CancelLatch& cancel);

  using SumRuns = void (*)(const std::uint32_t*, const std::ptrdiff_t*, int, std::uint32_t*);

private:
  template <int Slots>
  void prefixRow(std::uint32_t* out, int j, int k) const;
  const std::uint32_t* entry(int e, int j, int k) const {
    const std::size_t at = ((std::size_t(k - firstPlane_) * std::size_t(rowsPerPlane_) + std::size_t(j + reach_.y)) * std::size_t(rowLength_) +
                            std::size_t(e + reach_.x)) * std::size_t(slots_);
    return prefix_.data() + at;
  }
  std::array<int, 3> size_;
  glm::ivec3 reach_;
  int bins_;
  std::uint32_t unit_;
  int slots_, rowLength_, rowsPerPlane_;
  SumRuns sum_;                          ///< the kernel for this many slots (null: any width)
  const Positions& position_;
  std::vector<int> layerEnd_;            ///< runs are sorted by layer: where each layer's runs end
  std::vector<std::ptrdiff_t> deltas_;   ///< per run, its low and high entries from a point's own
  int firstPlane_ = 0;                   ///< the grid plane of the buffer's first plane
  std::vector<std::uint32_t, ZeroPageAllocator<std::uint32_t>> prefix_;
};

} // namespace tv
