#pragma once
/// Refuses absurd image sizes before anything is allocated.
#include <array>
#include <cstddef>
#include <string>

namespace tv {

/// Largest voxel count an image may have (2^31 voxels, 8 GiB as float).
constexpr std::size_t kMaxVoxels = std::size_t(1) << 31;
/// Largest extent along one axis.
constexpr std::size_t kMaxDimension = 65536;

/// Bytes of memory available now (MemAvailable of /proc/meminfo), 0 if unknown; at most
/// $TUMORVIS_MEMORY_LIMIT_MB MiB when that is set (a limit for shared machines, the fuzz
/// targets and tests that need the refusal to happen on any machine).
std::size_t availableMemoryBytes();

/// Throws InputError naming `subject` if an image of `size` voxels of `bytesPerVoxel`
/// bytes is beyond the caps or beyond the memory available now.
void checkAllocation(const std::string& subject, const std::array<std::size_t, 3>& size,
                     std::size_t bytesPerVoxel);

} // namespace tv
