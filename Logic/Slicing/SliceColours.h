#pragma once
/// Colour maps of the 2D views.
#include <glm/glm.hpp>

#include <algorithm>

namespace tv {

/// The "hot" (black body) map of PET fusion: black -> red -> yellow -> white over t in 0..1
/// (red rises over the first third, green over the second, blue over the last).
inline glm::vec3 hotColour(float t) {
  t = std::clamp(t, 0.f, 1.f);
  return {std::clamp(3.f * t, 0.f, 1.f), std::clamp(3.f * t - 1.f, 0.f, 1.f), std::clamp(3.f * t - 2.f, 0.f, 1.f)};
}

} // namespace tv
