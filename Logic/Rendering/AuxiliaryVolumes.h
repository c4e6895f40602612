#pragma once
/// Auxiliary structures the ray caster may use, each built by the effect graph only when a
/// requested effect needs it.
#include "Core/Image.h"
#include "Rendering/TransferFunction.h"
#include "Rendering/VolumeSampler.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace tv {

struct BrickLookup;

/// Zeroed memory from the system: large blocks are fresh pages (huge pages where the system
/// allows: one page fault per 2 MB instead of per 4 KB), which cost nothing until touched.
void* allocateZeroPages(std::size_t bytes);
void freeZeroPages(void* p, std::size_t bytes) noexcept;

/// Elements value-initialised by doing nothing on memory from allocateZeroPages: a large
/// table that is only partly written costs only the pages written.
template <typename T>
struct ZeroPageAllocator {
  using value_type = T;
  ZeroPageAllocator() = default;
  template <typename U>
  ZeroPageAllocator(const ZeroPageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateZeroPages(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { freeZeroPages(p, n * sizeof(T)); }
  template <typename U>
  void construct(U*) noexcept {
    static_assert(std::is_trivially_copyable_v<U>); // plain numbers: zero bytes are zeros
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) { ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...); }
  template <typename U>
  bool operator==(const ZeroPageAllocator<U>&) const noexcept { return true; }
  template <typename U>
  bool operator!=(const ZeroPageAllocator<U>&) const noexcept { return false; }
};

/// Central-difference gradient of the classified opacity, per voxel, in index space.
/// With `bricks` (classified under the same table), only the voxels a sample of non-zero
/// opacity can read - the corners of cells in bricks that may be visible - are computed;
/// the rest stay zero (every reader shades only samples of non-zero opacity).
struct GradientVolume {
  std::array<std::size_t, 3> size{};
  std::vector<glm::vec3, ZeroPageAllocator<glm::vec3>> gradients;
  template <typename T>
  static GradientVolume build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup* bricks = nullptr);
  glm::vec3 trilinear(const glm::vec3& p) const;
  /// At a cell of the scalar volume's sampler (same grid).
  TV_INLINE glm::vec3 trilinearAt(const GridCell& c) const { return interpolateCell(gradients.data(), c); }
};

/// Min and max of the voxels each brick's samples can interpolate from.
struct BrickMinMax {
  int brickSize = 8;
  std::array<int, 3> bricks{};
  std::vector<float> minimum, maximum;
  template <typename T>
  static BrickMinMax build(const Image<T>& volume, int brickSize);
  std::size_t index(int bi, int bj, int bk) const { return std::size_t(bi + bricks[0] * (bj + bricks[1] * bk)); }
};

/// Per brick: 0 when a sample in it can have non-zero opacity under the table; otherwise
/// the brick is empty and the value is its chessboard distance (in bricks, at most 255) to
/// the nearest brick that is not, so every brick closer than that is empty too.
std::vector<std::uint8_t> classifyBricks(const BrickMinMax& bricks, const TransferFunctionTable& table);
/// Per brick the classes call visible: its chessboard distance (in bricks, at most 255) to the
/// nearest empty brick, so every brick closer than that is visible too (0 for empty bricks).
/// A ray in a visible brick may sample on without a brick test until it leaves that cube.
std::vector<std::uint8_t> visibleReach(const BrickMinMax& bricks, const std::vector<std::uint8_t>& classes);

/// Per voxel cell (the 8 voxels a trilinear or nearest sample in it reads, named by its
/// lowest corner): can a sample there have non-zero opacity under the table? One bit per
/// voxel, so the test costs a load from a structure 1/32 the size of a float volume: inside
/// bricks that may be visible, samples in air need neither interpolation nor lookup.
struct CellOccupancy {
  std::vector<std::uint64_t> bits;
  /// `bricks` (classified under the same table), when given, spares reading cells in empty bricks.
  template <typename T>
  static CellOccupancy build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup* bricks = nullptr);
  TV_INLINE bool visible(std::size_t cell) const { return visible(bits.data(), cell); }
  /// The same on the bits' array (a loop holds the pointer instead of reloading it).
  TV_INLINE static bool visible(const std::uint64_t* bits, std::size_t cell) { return (bits[cell >> 6] >> (cell & 63)) & 1u; }
};

/// Which brick a sample falls in and whether that brick can be skipped, for every pass
/// that samples the volume (ray casting, slicing, light propagation). Keeps the brick grid's
/// numbers itself, so the per-sample tests read no pointers but the classes.
struct BrickLookup {
  const BrickMinMax* bricks = nullptr;
  const std::vector<std::uint8_t>* classes = nullptr; ///< null: nothing is skipped
  int shift = -1; ///< log2 of the brick size when it is a power of two
  int size = 1, lastX = 0, lastY = 0, lastZ = 0;
  std::size_t strideY = 0, strideZ = 0;
  const std::uint8_t* classData = nullptr;
  const std::uint8_t* reachData = nullptr; ///< visibleReach of the classes; null: a visible region is one brick
  /// How far a region's cube extends beyond its brick (voxels), by empty distance d (0-255)
  /// and, from 256 on, by the visible reach of a visible brick: (reach - 1) bricks. An empty
  /// cube (the brick and d - 1 bricks around it) is shrunk by a hundredth of a voxel, so
  /// rounding of sample positions can never carry a leap into a visible brick; a visible
  /// cube's end may be off by rounding (a sample more or less is tested again). A table: the
  /// conversion and arithmetic it replaces sat on every region's dependent chain.
  std::array<double, 512> grow{};

  BrickLookup(const BrickMinMax* b, const std::vector<std::uint8_t>* c, const std::vector<std::uint8_t>* reach = nullptr)
      : bricks(b), classes(b ? c : nullptr) {
    if (!b) return;
    for (int s = 0; s < 16; ++s)
      if (b->brickSize == (1 << s)) shift = s;
    size = b->brickSize;
    lastX = b->bricks[0] - 1;
    lastY = b->bricks[1] - 1;
    lastZ = b->bricks[2] - 1;
    strideY = std::size_t(b->bricks[0]);
    strideZ = std::size_t(b->bricks[0]) * std::size_t(b->bricks[1]);
    classData = classes ? classes->data() : nullptr;
    reachData = classes && reach ? reach->data() : nullptr;
    for (int r = 0; r < 256; ++r) {
      const double cube = double(std::max(r - 1, 0)) * double(size);
      grow[std::size_t(r)] = cube - (r > 0 ? 0.01 : 0.0);
      grow[std::size_t(256 + r)] = cube;
    }
  }
  /// Brick indices of an index-space point inside the box.
  TV_INLINE glm::ivec3 brickOf(const glm::vec3& q) const {
    auto one = [&](float c, int last) { return std::min(shift >= 0 ? int(c) >> shift : int(c) / size, last); };
    return {one(q.x, lastX), one(q.y, lastY), one(q.z, lastZ)};
  }
  /// 0: may be visible; d > 0: empty, and so is every brick within chessboard distance d - 1.
  TV_INLINE std::size_t brickIndex(const glm::ivec3& b) const { return std::size_t(b.x) + strideY * std::size_t(b.y) + strideZ * std::size_t(b.z); }
  TV_INLINE int emptyDistance(const glm::ivec3& b) const { return classData ? classData[brickIndex(b)] : 0; }
  /// Of a visible brick (asked only for those): its visibleReach, 1 without one.
  TV_INLINE int visibleReach(const glm::ivec3& b) const { return reachData ? reachData[brickIndex(b)] : 1; }
  TV_INLINE bool emptyBrick(const glm::ivec3& b) const { return emptyDistance(b) != 0; }
  TV_INLINE bool empty(const glm::vec3& q) const { return classData && emptyBrick(brickOf(q)); }
};

/// Empty-space leaping along one ray q(t) = origin + t direction (index space, t in mm).
/// For a point of the ray, `region` gives the parameter at which the ray leaves the empty
/// cube of bricks around the point's brick (the brick and every brick within its empty
/// distance - 1), or leaves the point's brick when that brick may be visible: one box exit
/// per region instead of a brick test per sample.
struct BrickRay {
  struct Region {
    bool empty = false;
    double leave = 0; ///< ray parameter where the region ends
  };
  const BrickLookup& lookup;
  /// Per axis, with the exit face at brick b: t = (b size + start) inverse + grow |inverse| + idle
  /// = b perBrick + offset + grow |inverse|, where grow widens an empty cube; idle is +inf on
  /// an axis the ray does not move along. Written as two multiply-adds, only the last waits
  /// for the brick's class (profile: a region is a chain of ~60 cycles - brick, class, reach,
  /// the exits, the next sample - and an opaque ray's regions are a third of its time).
  glm::dvec3 perBrick, offset, absInverse;

  /// `inverse`: 1 / direction per axis, 0 where the direction is 0 (RayBox.h's `reciprocal`).
  BrickRay(const BrickLookup& l, const glm::dvec3& origin, const glm::dvec3& inverse) : lookup(l) {
    for (int a = 0; a < 3; ++a) {
      const double start = (inverse[a] > 0.0 ? double(lookup.size) : 0.0) - origin[a]; // the upper face going up
      const double idle = inverse[a] != 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
      perBrick[a] = double(lookup.size) * inverse[a];
      offset[a] = start * inverse[a] + idle;
      absInverse[a] = std::abs(inverse[a]);
    }
  }
  /// q must lie inside the volume's box.
  TV_INLINE Region region(const glm::vec3& q) const {
    const glm::ivec3 b = lookup.brickOf(q);
    const int d = lookup.emptyDistance(b);
    const double grow = d > 0 ? lookup.grow[d] : lookup.grow[256 + lookup.visibleReach(b)];
    double leave = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double t = (double(b[a]) * perBrick[a] + offset[a]) + grow * absInverse[a];
      leave = t < leave ? t : leave;
    }
    return {d > 0, leave};
  }
};

/// Leaping for a march whose sample k stands for [enter + k step, + step) and is taken at
/// its middle: `skip` says whether sample k (at q) lies in empty space and then moves k to
/// the first sample after that space. Samples keep their places, so leaping changes no image.
struct SampleLeaper {
  BrickRay ray;
  double enter, exit, step, inverseStep;
  std::int64_t testFrom = 0; ///< samples before this one lie in a brick already found visible

  SampleLeaper(const BrickLookup& l, const glm::dvec3& origin, const glm::dvec3& inverse, double enterT, double exitT, double stepMm)
      : ray(l, origin, inverse), enter(enterT), exit(exitT), step(stepMm), inverseStep(1.0 / stepMm) {}

  /// The first sample whose (whole-step) middle lies at or beyond parameter t.
  std::int64_t firstSampleFrom(double t) const {
    const double x = (std::min(t, exit + step) - enter) * inverseStep - 0.5;
    if (!(x > 0.0)) return 0;
    return std::int64_t(std::ceil(x)); // one rounding instruction in the AVX2 build
  }
  /// Region-at-a-time marching: for sample k (at q) not inside a region already found
  /// visible, the first sample after k's region, and whether that region is empty (its
  /// samples can be skipped) or visible (they must all be taken). Without bricks the whole
  /// ray is one visible region.
  struct Span {
    bool empty;
    std::int64_t next;
  };
  TV_INLINE Span span(std::int64_t k, const glm::vec3& q) const {
    if (!ray.lookup.classes) return {false, std::numeric_limits<std::int64_t>::max()};
    const BrickRay::Region region = ray.region(q);
    return {region.empty, std::max(k + 1, firstSampleFrom(region.leave))};
  }
  /// Sample-at-a-time marching (the tumor context view): the same regions through `span`.
  TV_INLINE bool skip(std::int64_t& k, const glm::vec3& q) {
    if (!ray.lookup.classes || k < testFrom) return false;
    const Span region = span(k, q);
    if (region.empty) {
      k = region.next; // every sample before `next` lies in empty bricks
      return true;
    }
    testFrom = region.next;
    return false;
  }
};

/// Opacity gradient (index space) at p from six TF-classified samples, when no gradient
/// volume is cached.
template <typename T>
glm::vec3 opacityGradient(const VolumeSampler<T>& s, const TransferFunctionTable& t, const glm::vec3& p, Interpolation mode) {
  auto alpha = [&](float dx, float dy, float dz) { return t.lookup(s.sample(p + glm::vec3(dx, dy, dz), mode)).a; };
  return 0.5f * glm::vec3(alpha(1, 0, 0) - alpha(-1, 0, 0), alpha(0, 1, 0) - alpha(0, -1, 0), alpha(0, 0, 1) - alpha(0, 0, -1));
}

} // namespace tv
