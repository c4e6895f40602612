#include "IO/DicomUid.h"

#include <algorithm>
#include <cstdint>

namespace tv {

std::string uidFromSeed(const std::string& seed) {
  // Two independent 64-bit FNV-1a hashes make the 128 bits.
  auto fnv = [&](std::uint64_t basis) {
    std::uint64_t h = basis;
    for (unsigned char c : seed) {
      h ^= c;
      h *= 1099511628211ULL;
    }
    return h;
  };
  unsigned __int128 value = (static_cast<unsigned __int128>(fnv(14695981039346656037ULL)) << 64) |
                            fnv(0x84222325cbf29ce4ULL);
  value &= ~(static_cast<unsigned __int128>(0xC0) << 120); // stay below 2^126: at most 38 digits
  std::string digits;
  do {
    digits.push_back(char('0' + int(value % 10)));
    value /= 10;
  } while (value != 0);
  std::reverse(digits.begin(), digits.end());
  return "2.25." + digits;
}

} // namespace tv
