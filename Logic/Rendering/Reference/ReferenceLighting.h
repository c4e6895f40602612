#pragma once
/// Brute-force ground truth of what each illumination model approximates (issue 21): at a
/// point x, by Monte Carlo over directions, the light factor the model's shading multiplies.
/// Transmittance along a direction w over a length L is the product of (1 - alpha) of the TF
/// opacity per mm, corrected for a fine step, from x itself outward, stopping where the ray
/// leaves the volume's box (outside is empty):
///   ambient-occlusion           mean over the sphere of T(x, w, radius_mm)
///   (multi)directional occl.    mean over the cone (half angle, cone length) toward the
///                               model's light (the camera for directional occlusion) of T
///   shadow-volume, half-angle   T(x, toLight, to the box) (single scattering, hard light)
///   spherical-harmonics         (1 - ambient) mean over the disk light of T(x, w, ray length)
///                               + ambient mean over the sphere of T(x, w, ray length)
///   none, phong                 1 (no approximation of light transport)
/// Directions: a fixed equal-area set (spherical Fibonacci lattice, or its cap analogue for
/// cones and the disk) under a random rotation drawn per point from (seed, stream): each
/// direction is uniform, so the mean is unbiased; neighbouring points get independent
/// rotations, so the residual error is noise, not structure. Slow on purpose: tests and
/// `bench accuracy --truth` only.
#include "Rendering/Reference/LightDefinition.h"
#include "Rendering/RenderRequest.h"

#include <cstdint>

namespace tv::reference {

struct ReferenceSettings {
  int directions = 256;           ///< Monte Carlo directions per point
  double visibilityStepMm = 0.25; ///< march step of the visibility rays
  double viewStepMm = 0.25;       ///< march step of the view rays (ReferenceRenderer)
  std::uint64_t seed = 1;
  /// convergedReference only: when > 0, directions are added (doubling) until the estimated
  /// noise RMSE of the image is below this, up to `maxDirections`.
  double targetNoise = 0;
  int maxDirections = 1024;
};

/// The light factor in [0, 1] of `request.model` at a continuous volume-index point (see the
/// table above); `stream` selects the point's random rotation (same stream, same answer).
double referenceLight(const RenderRequest& request, const glm::dvec3& indexPoint, const ReferenceSettings& settings = {},
                      std::uint64_t stream = 0);

/// What `request.model` approximates (the table above): its descriptor's `reference`.
/// Throws InputError for a model that has none (auto, or a model without a reference yet).
LightDefinition lightDefinition(const RenderRequest& request);

/// Visibility over a cone of `settings` (half angle clamped to 0..89 degrees, cone length)
/// around `axis`: what directional and multidirectional occlusion approximate.
LightDefinition coneVisibility(const glm::dvec3& axis, const OcclusionSettings& settings);

/// Toward the request's first light in the world this frame (the camera's back when it has none).
glm::dvec3 toLightOf(const RenderRequest& request);

/// The TF table the renderer uses for this request (over the volume's value range).
TransferFunctionTable referenceTable(const RenderRequest& request);

} // namespace tv::reference
