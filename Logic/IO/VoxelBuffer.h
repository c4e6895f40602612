#pragma once
/// A voxel array with its geometry for the loaders' one-pass outputs (`convert`): unlike
/// Image's std::vector it is not zero-filled by the allocating thread before the readers
/// write it (perf record of `convert`: that memset and its page faults were 21 % of the
/// command, on one thread), and it asks for transparent huge pages (madvise), so a 14 MB
/// volume takes 7 page faults instead of 3500, spread over the reader threads.
/// Written by hand: std::vector, ITK's and TBB's allocators all initialise or use small pages.
#include "Core/Geometry.h"

#include <cstddef>
#include <cstdint>

namespace tv {

class RawVoxelMemory {
public:
  explicit RawVoxelMemory(std::size_t bytes); ///< throws std::bad_alloc
  ~RawVoxelMemory();
  RawVoxelMemory(RawVoxelMemory&& other) noexcept;
  RawVoxelMemory& operator=(RawVoxelMemory&& other) noexcept;
  RawVoxelMemory(const RawVoxelMemory&) = delete;
  RawVoxelMemory& operator=(const RawVoxelMemory&) = delete;
  void* data() const { return data_; }

private:
  void release() noexcept;
  void* mapping_ = nullptr;
  std::size_t mappingBytes_ = 0;
  void* data_ = nullptr;
};

/// geometry.voxelCount() values of T, i fastest; the content is zero until written (fresh pages).
template <typename T>
struct VoxelBuffer {
  explicit VoxelBuffer(const Geometry& g) : geometry(g), memory(g.voxelCount() * sizeof(T)) {}
  T* data() { return static_cast<T*>(memory.data()); }
  const T* data() const { return static_cast<const T*>(memory.data()); }
  std::size_t size() const { return geometry.voxelCount(); }

  Geometry geometry;
  RawVoxelMemory memory;
};

} // namespace tv
