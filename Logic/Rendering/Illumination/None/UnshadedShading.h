#pragma once
/// The shading policy of the `none` model: the classified colour as it is (emission and
/// absorption only). AlwaysTrilinear: the request's interpolation is known to be trilinear.
#include "Rendering/Shading/ShadingPolicy.h"

namespace tv {

template <bool AlwaysTrilinear>
struct UnshadedShading {
  static constexpr bool alwaysTrilinear = AlwaysTrilinear;
  struct Frame {};
  static Frame frame(const ShadingSetup&) { return {}; }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame&, const VolumeSampler<T>&, const GridCell&, const glm::vec3&, const glm::vec3& rgb) {
    return rgb;
  }
};

} // namespace tv
