#include "Core/MemoryLimits.h"

#include "Core/Error.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tv {

std::size_t availableMemoryBytes() {
  std::size_t available = 0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") {
      available = kib * 1024;
      break;
    }
  if (const char* limit = std::getenv("TUMORVIS_MEMORY_LIMIT_MB")) {
    char* end = nullptr;
    const unsigned long long mib = std::strtoull(limit, &end, 10);
    if (end != limit && *end == '\0' && mib > 0) {
      const std::size_t bytes = std::size_t(mib) << 20;
      available = available == 0 ? bytes : std::min(available, bytes);
    }
  }
  return available;
}

void checkAllocation(const std::string& subject, const std::array<std::size_t, 3>& size,
                     std::size_t bytesPerVoxel) {
  std::ostringstream dims;
  dims << size[0] << "x" << size[1] << "x" << size[2];
  for (std::size_t extent : size) {
    if (extent == 0) throw InputError(subject, "image has an empty dimension (" + dims.str() + ")");
    if (extent > kMaxDimension)
      throw InputError(subject, "absurd image dimensions " + dims.str() + " (at most " +
                                    std::to_string(kMaxDimension) + " per axis)");
  }
  // Multiply with overflow in mind: each factor is at most 2^16, the product fits 2^48.
  const std::size_t voxels = size[0] * size[1] * size[2];
  if (voxels > kMaxVoxels)
    throw InputError(subject, "absurd image dimensions " + dims.str() + " (" +
                                  std::to_string(voxels) + " voxels, at most " +
                                  std::to_string(kMaxVoxels) + ")");
  const std::size_t bytes = voxels * bytesPerVoxel;
  const std::size_t available = availableMemoryBytes();
  if (available != 0 && bytes > available)
    throw InputError(subject, "image of " + dims.str() + " needs " + std::to_string(bytes >> 20) +
                                  " MiB, more than the " + std::to_string(available >> 20) +
                                  " MiB available");
}

} // namespace tv
