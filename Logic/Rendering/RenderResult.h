#pragma once
/// What a render returns: linear premultiplied RGBA, depth (mm from the eye; +inf where a
/// ray reached no surface), first-hit world position, time per pass and what was built.
#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace tv {

struct RenderResult {
  int width = 0, height = 0;
  std::vector<glm::vec4> color;  ///< premultiplied linear RGBA
  std::vector<float> depth;      ///< +inf: no surface
  std::vector<glm::vec3> firstHit;
  std::map<std::string, double> passMs;
  std::uint64_t samples = 0;
  std::vector<std::string> built; ///< auxiliary structures built for this frame
  std::size_t workingBytes = 0;   ///< per-frame buffers of the model (light or occlusion buffers)
  std::string model;              ///< the model that rendered (Auto resolves to one)
  std::vector<std::string> notes; ///< why Auto chose, settings a model had to clamp

  /// Clears to an empty image of the size: transparent, no depth.
  void allocate(int w, int h) {
    width = w;
    height = h;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    color.assign(pixels, glm::vec4(0.f));
    depth.assign(pixels, noDepth());
    firstHit.assign(pixels, glm::vec3(0.f));
  }
  static constexpr float noDepth() { return std::numeric_limits<float>::infinity(); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

} // namespace tv
