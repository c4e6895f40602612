#pragma once
/// The tumor views' policies for the ray-march core (Rendering/RayMarch.h): the tumor index
/// classified by overlap code (nearest voxel), its headlight shading, and the tumor
/// intersection closeup's two-level classification and compositing (thesis 7.3).
#include "Comparison/ComparisonState.h"
#include "Core/Image.h"
#include "Core/Inline.h"
#include "Rendering/Compositing.h"
#include "Rendering/RayBox.h"
#include "Rendering/RenderResult.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace tv {

/// Overlap code of a voxel for one time point (nearest voxel of an index-space point).
struct CodeSampler {
  const ImageU8& index;
  int shift;
  TV_INLINE int code(const glm::vec3& q) const {
    const auto& n = index.geometry.size;
    const int i = std::clamp(int(std::floor(q.x + 0.5f)), 0, int(n[0]) - 1), j = std::clamp(int(std::floor(q.y + 0.5f)), 0, int(n[1]) - 1),
              k = std::clamp(int(std::floor(q.z + 0.5f)), 0, int(n[2]) - 1);
    return (index.voxels[std::size_t(i) + n[0] * (std::size_t(j) + n[1] * std::size_t(k))] >> shift) & 7;
  }
  /// Outward normal (index space, unnormalised) of the tumor at q from its presence around.
  glm::vec3 normal(const glm::vec3& q) const {
    auto present = [&](float dx, float dy, float dz) { return code(q + glm::vec3(dx, dy, dz)) ? 1.f : 0.f; };
    return -glm::vec3(present(1, 0, 0) - present(-1, 0, 0), present(0, 1, 0) - present(0, -1, 0), present(0, 0, 1) - present(0, 0, -1));
  }
};

/// Tumor of the time point as an opaque surface: any voxel with a code is hit.
struct OpaqueTumor {
  struct Sample {
    int code;
    float alpha;
  };
  const CodeSampler& codes;
  TV_INLINE bool operator()(const glm::vec3& q, double, double, bool, Sample& s) const {
    s.code = codes.code(q);
    s.alpha = 1.f;
    return s.code != 0;
  }
};

/// The overlap colour lit by a headlight: enough to read shape, no gradients needed.
struct TumorHeadlight {
  const CodeSampler& codes;
  glm::mat3 indexGradientToWorld;
  glm::vec3 toEye;
  /// The headlight's brightness on the tumor surface at q.
  float brightness(const glm::vec3& q) const {
    const glm::vec3 worldNormal = indexGradientToWorld * codes.normal(q);
    const float length = glm::length(worldNormal);
    const float diffuse = length > 1e-6f ? std::abs(glm::dot(worldNormal / length, toEye)) : 1.f;
    return 0.35f + 0.65f * diffuse;
  }
  template <typename Sample>
  glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    return overlapColour(s.code) * brightness(q);
  }
};

/// The closeup's classification along one ray: outside the lens every region is nearly
/// transparent tumor; inside it the selected regions (overlap mode) or shown masks (mask mode)
/// are surfaces, entered where the ray enters them; the rest is not drawn.
struct CloseupRegions {
  struct Sample {
    int code = 0;     ///< the voxel's region
    int entered = 0;  ///< in the lens: the region (overlap mode) or mask bits entered here
    bool inLens = false;
    glm::dvec3 world{0.0};
  };
  const CodeSampler& codes;
  const Ray& ray;
  const std::array<bool, 8>& selected;
  bool overlapMode;
  int shownMasks;
  glm::dvec3 lensCentre;
  double radius2;
  int previous = 0; ///< what the last lens sample showed: a region code, or mask bits

  /// The lens test takes the sample's world point from the march's t at the sample's middle
  /// (t is the same in world and index space).
  TV_INLINE bool operator()(const glm::vec3& q, double t, double length, bool, Sample& s) {
    s.code = codes.code(q);
    s.world = ray.origin + ray.direction * (t + 0.5 * length);
    s.inLens = glm::dot(s.world - lensCentre, s.world - lensCentre) <= radius2;
    if (!s.inLens) {
      previous = 0;
      s.entered = 0;
      return s.code != 0;
    }
    const int shown = overlapMode ? (selected[std::size_t(s.code)] ? s.code : 0) : (s.code & shownMasks);
    s.entered = overlapMode ? (shown != previous ? shown : 0) : (shown & ~previous);
    previous = shown;
    return s.entered != 0;
  }
};

/// The closeup's light: the headlight on lens surfaces, none on the transparent tumor outside
/// (white: the compositing gives the colours).
struct CloseupShading : TumorHeadlight {
  template <typename Sample>
  glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    return glm::vec3(s.inLens ? brightness(q) : 1.f);
  }
};

/// The closeup's compositing: transparent tumor outside the lens at `outside` opacity per
/// step (its first sample's depth kept as the outer depth, for contour hints of occluders);
/// the first lens surface discards what lay in front of it and records the depth; each
/// surface entered composites its colour at its opacity; ends at `termination`.
struct CloseupCompositing {
  const std::array<double, 8>& opacity;
  bool overlapMode;
  float outside, termination;
  glm::vec4 color{0.f};
  float depth = RenderResult::noDepth(), outerDepth = RenderResult::noDepth();
  glm::vec3 hit{0.f};

  template <typename Sample>
  TV_INLINE bool operator()(const glm::vec3& light, const Sample& s, double t, double length) {
    const float middle = float(t + 0.5 * length);
    if (!s.inLens) {
      if (!std::isfinite(outerDepth)) outerDepth = middle;
      compositeFrontToBack(color, overlapColour(s.code) * light, outside);
      return color.a >= termination;
    }
    if (!std::isfinite(depth)) {
      color = glm::vec4(0.f); // the first lens hit discards what lay in front of it
      depth = middle;
      hit = glm::vec3(s.world);
    }
    auto surface = [&](int colour) { compositeFrontToBack(color, overlapColour(colour) * light, float(std::clamp(opacity[std::size_t(colour)], 0.0, 1.0))); };
    if (overlapMode) surface(s.entered); // the region's overlap colour
    else
      for (int mask : {1, 2, 4})
        if (s.entered & mask) surface(mask); // each mask entered here, in its own colour
    return color.a >= termination;
  }
};

} // namespace tv
