#pragma once
/// What the ray caster does to a classified sample, as a compile-time policy: the ray loop
/// (RayCaster.cpp, castRaysWith<Policy>) is instantiated per policy, so the per-sample code
/// tests no frame constants. A model's descriptor picks the policy per frame (its castRays).
/// A policy is a struct with
///   static constexpr bool alwaysTrilinear; // true: sample trilinearly without reading the request
///   struct Frame { ... };                  // per-frame constants
///   static Frame frame(const ShadingSetup&);
///   template <typename T>
///   static glm::vec3 shade(const Frame&, const VolumeSampler<T>&, const GridCell&, const glm::vec3& q, const glm::vec3& rgb);
/// where q is the sample's index-space position and rgb its classified colour; the result is
/// the colour composited with the sample's (unchanged) opacity. New policies are listed in
/// Illumination/ShadingPolicies.h (the ray caster instantiates each there).
#include "Core/Inline.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/RayCaster.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeSampler.h"

#include <vector>

namespace tv {

/// What a policy's frame is made from.
struct ShadingSetup {
  const RenderRequest& request;
  const RayCastInputs& inputs;
  const IndexSpace& space;
  const std::vector<ShadingLight>& lights; ///< the request's lights in the scene, this frame
};

} // namespace tv
