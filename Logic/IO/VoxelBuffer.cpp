#include "IO/VoxelBuffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>
#include <utility>

namespace tv {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20; // x86-64's transparent huge page
}

RawVoxelMemory::RawVoxelMemory(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  // Over-map by one huge page and start at a 2 MiB boundary, so whole huge pages fit.
  mappingBytes_ = bytes + kHugePage;
  mapping_ = mmap(nullptr, mappingBytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapping_ == MAP_FAILED) {
    mapping_ = nullptr;
    throw std::bad_alloc();
  }
  const auto start = reinterpret_cast<std::uintptr_t>(mapping_);
  data_ = reinterpret_cast<void*>((start + kHugePage - 1) / kHugePage * kHugePage);
  if (bytes >= kHugePage) (void)madvise(data_, bytes, MADV_HUGEPAGE); // a hint: small pages if refused
}

RawVoxelMemory::~RawVoxelMemory() { release(); }

RawVoxelMemory::RawVoxelMemory(RawVoxelMemory&& other) noexcept
    : mapping_(std::exchange(other.mapping_, nullptr)), mappingBytes_(std::exchange(other.mappingBytes_, 0)),
      data_(std::exchange(other.data_, nullptr)) {}

RawVoxelMemory& RawVoxelMemory::operator=(RawVoxelMemory&& other) noexcept {
  if (this != &other) {
    release();
    mapping_ = std::exchange(other.mapping_, nullptr);
    mappingBytes_ = std::exchange(other.mappingBytes_, 0);
    data_ = std::exchange(other.data_, nullptr);
  }
  return *this;
}

void RawVoxelMemory::release() noexcept {
  if (mapping_) munmap(mapping_, mappingBytes_);
  mapping_ = data_ = nullptr;
  mappingBytes_ = 0;
}

} // namespace tv
