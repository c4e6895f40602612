#pragma once
/// Shared by the libFuzzer targets: each input becomes a file (the readers take paths), and
/// the memory limit is lowered so that a refused size is an InputError, not an out-of-memory
/// report of the fuzzer.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace tv::fuzz {

/// Where the inputs go: /dev/shm (memory) when there is one, else /tmp. The readers take
/// paths (ITK's NIfTI reader reads files only; the DICOM scanner's size checks compare with
/// the file's size), so a file it is, but one that never touches a disk.
inline const std::string& scratchFolder() {
  static const std::string folder = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return folder;
}

/// A per-process file with the given extension holding exactly the input's bytes.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = scratchFolder() + "/tv-fuzz-" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

/// 512 MiB: under libFuzzer's default 2 GiB RSS limit with room for ITK's and DCMTK's copies.
inline void limitMemory() { setenv("TUMORVIS_MEMORY_LIMIT_MB", "512", 1); }

} // namespace tv::fuzz

/// ASan's defaults for every target (one translation unit per target includes this header):
/// DCMTK sizes an element's buffer by its length field before reading it and handles a null
/// from new(nothrow); a fuzzed length of 1.5 GB made ASan's allocator map and clear 1.5 GB
/// per input (9 s; regressions/dicom/timeout-a652...), where a release build's malloc hands
/// out untouched pages. Above 1 GiB - twice our own memory limit here - the allocation fails
/// at once instead. Our code never asks for that much: its size checks refuse first.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1:max_allocation_size_mb=1024"; }
