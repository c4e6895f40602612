#include "Tumor/CurveSkeleton.h"

#include "Tumor/Components.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

namespace tv {

namespace {

constexpr int kCentre = 13;

bool set(std::uint32_t n, int bit) { return (n >> bit) & 1u; }

/// The components of the voxels in `members` (bits of the 3x3x3 block) under 26- or
/// 6-adjacency, each as a bit set.
std::vector<std::uint32_t> components(std::uint32_t members, int adjacency) {
  std::vector<std::uint32_t> out;
  std::uint32_t left = members;
  while (left) {
    int stack[27], top = 0;
    const int seed = __builtin_ctz(left);
    std::uint32_t component = 1u << seed;
    stack[top++] = seed;
    left &= ~(1u << seed);
    while (top) {
      const int v = stack[--top];
      const int x = v % 3, y = v / 3 % 3, z = v / 9;
      for (int w = 0; w < 27; ++w) {
        if (!set(left, w)) continue;
        const int dx = std::abs(w % 3 - x), dy = std::abs(w / 3 % 3 - y), dz = std::abs(w / 9 - z);
        if (adjacency == 26 ? std::max({dx, dy, dz}) == 1 : dx + dy + dz == 1) {
          left &= ~(1u << w);
          component |= 1u << w;
          stack[top++] = w;
        }
      }
    }
    out.push_back(component);
  }
  return out;
}

std::uint32_t maskOf(bool (*select)(int, int, int)) {
  std::uint32_t m = 0;
  for (int n = 0; n < 27; ++n)
    if (n != kCentre && select(n % 3 - 1, n / 3 % 3 - 1, n / 9 - 1)) m |= 1u << n;
  return m;
}

const std::uint32_t kN18 = maskOf([](int x, int y, int z) { return std::abs(x) + std::abs(y) + std::abs(z) <= 2; });
const std::uint32_t kN6 = maskOf([](int x, int y, int z) { return std::abs(x) + std::abs(y) + std::abs(z) == 1; });
const std::uint32_t kN26 = (1u << 27) - 1u - (1u << kCentre);

/// Removes side branches of fewer than `minimumLength` voxels: walks from each end point to
/// the first junction (3 or more neighbours) and deletes the walk when it is short. A curve
/// without junctions (a line, a loop, a single voxel) is never touched, so nothing vanishes.
void pruneShortBranches(ImageU8& skeleton, int minimumLength) {
  const auto& size = skeleton.geometry.size;
  const int nx = int(size[0]), ny = int(size[1]), nz = int(size[2]);
  auto on = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && skeleton.at(std::size_t(i), std::size_t(j), std::size_t(k));
  };
  auto neighbours = [&](int i, int j, int k, std::vector<std::array<int, 3>>* out) {
    int n = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy || dz) && on(i + dx, j + dy, k + dz)) {
            ++n;
            if (out) out->push_back({i + dx, j + dy, k + dz});
          }
    return n;
  };
  std::vector<std::array<int, 3>> ends;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (on(i, j, k) && neighbours(i, j, k, nullptr) == 1) ends.push_back({i, j, k});
  for (const auto& end : ends) {
    std::vector<std::array<int, 3>> path{end};
    std::array<int, 3> previous{-1, -1, -1}, current = end;
    bool junction = false;
    while (int(path.size()) <= minimumLength) {
      std::vector<std::array<int, 3>> next;
      neighbours(current[0], current[1], current[2], &next);
      next.erase(std::remove(next.begin(), next.end(), previous), next.end());
      for (const auto& p : path) next.erase(std::remove(next.begin(), next.end(), p), next.end());
      if (next.empty()) break;        // the end of an isolated short curve: keep it
      if (next.size() > 1 || neighbours(next[0][0], next[0][1], next[0][2], nullptr) >= 3) {
        junction = true;              // reached the main skeleton
        break;
      }
      previous = current;
      current = next[0];
      path.push_back(current);
    }
    if (junction && int(path.size()) < minimumLength)
      for (const auto& p : path) skeleton.at(std::size_t(p[0]), std::size_t(p[1]), std::size_t(p[2])) = 0;
  }
}

} // namespace

bool isSimplePoint(std::uint32_t n) {
  // T26: the object voxels of N26* form one 26-component.
  if (components(n & kN26, 26).size() != 1) return false;
  // T6: one 6-component of the background in N18* touches a face neighbour of p.
  int touching = 0;
  for (std::uint32_t component : components(~n & kN18, 6)) touching += (component & kN6) != 0;
  return touching == 1;
}

ImageU8 curveSkeleton(const ImageU8& fullMask) {
  // Thin only the box around the object: each pass scans every voxel it holds.
  const VoxelBox box = boundingBox(fullMask, 1);
  ImageU8 result(fullMask.geometry, 0);
  if (box.empty()) return result;
  const ImageU8 mask = crop(fullMask, box);
  ImageU8 skeleton(mask.geometry, 0);
  const auto& size = mask.geometry.size;
  const int nx = int(size[0]), ny = int(size[1]), nz = int(size[2]);
  for (std::size_t n = 0; n < mask.voxels.size(); ++n) skeleton.voxels[n] = mask.voxels[n] != 0;
  auto at = [&](int i, int j, int k) -> std::uint8_t {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return 0;
    return skeleton.voxels[std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * std::size_t(k))];
  };
  auto neighbourhood = [&](int i, int j, int k) {
    std::uint32_t bits = 0;
    for (int n = 0; n < 27; ++n)
      if (at(i + n % 3 - 1, j + n / 3 % 3 - 1, k + n / 9 - 1)) bits |= 1u << n;
    return bits;
  };
  const int directions[6][3] = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 3>> candidates;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& d : directions) {
      candidates.clear();
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            if (!at(i, j, k) || at(i + d[0], j + d[1], k + d[2])) continue; // not a border in d
            // Never the last layer in this direction: a one-voxel-thick sheet or strip is
            // thinned by the other directions, so even widths do not erode away lengthwise.
            if (!at(i - d[0], j - d[1], k - d[2])) continue;
            const std::uint32_t bits = neighbourhood(i, j, k);
            if (__builtin_popcount(bits & kN26) <= 1) continue; // a curve end (or isolated): keep
            if (isSimplePoint(bits)) candidates.push_back({i, j, k});
          }
      // Remove one at a time, re-checking: removing a neighbour can make a point non-simple.
      for (const auto& c : candidates) {
        const std::uint32_t bits = neighbourhood(c[0], c[1], c[2]);
        if (__builtin_popcount(bits & kN26) <= 1 || !isSimplePoint(bits)) continue;
        skeleton.at(std::size_t(c[0]), std::size_t(c[1]), std::size_t(c[2])) = 0;
        changed = true;
      }
    }
  }
  pruneShortBranches(skeleton, 4);
  paste(result, skeleton, box);
  return result;
}

} // namespace tv
