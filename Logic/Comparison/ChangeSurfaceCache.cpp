#include "Comparison/ChangeSurfaceCache.h"

namespace tv {

std::shared_ptr<const ChangeSurface> ChangeSurfaceCache::get(int mask, int from, int to) {
  // One lock for the build too: two renders asking for the same surface build it once.
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = built_[{mask, from, to}];
  if (!slot) slot = std::make_shared<const ChangeSurface>(buildChangeSurface(*index_, mask, from, to));
  return slot;
}

} // namespace tv
