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

  static constexpr float noDepth() { return std::numeric_limits<float>::infinity(); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

} // namespace tv
