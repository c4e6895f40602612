#pragma once
/// The change surfaces of one tumor index, built on first use per mask and time-point pair
/// and kept (six at most). Thread-safe: the workstation's render worker asks for a surface
/// while the UI thread keeps the state; a surface handed out stays valid while held.
#include "Comparison/ChangeSurface.h"

#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace tv {

class ChangeSurfaceCache {
public:
  /// `index` must outlive the cache (TumorComparison makes a new cache for a new study).
  explicit ChangeSurfaceCache(const ImageU8* index) : index_(index) {}
  std::shared_ptr<const ChangeSurface> get(int mask, int from, int to);

private:
  const ImageU8* index_;
  std::mutex mutex_;
  std::map<std::tuple<int, int, int>, std::shared_ptr<const ChangeSurface>> built_;
};

} // namespace tv
