#pragma once
/// The light an illumination model approximates, as the brute-force reference integrates it
/// (ReferenceLighting.h's table). Each model's descriptor says its own (ModelDescriptor::reference),
/// so the reference and the truth bench never ask which model a request is.
#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace tv {
struct RenderRequest;
}

namespace tv::reference {

struct ReferenceSettings;

/// A reference whose light is a colour that depends on the sample's normal, material and
/// view, not one factor (sh-materials: probe x visibility x material function over the sphere).
class SampleShading {
public:
  virtual ~SampleShading() = default;
  /// The colour of the view-ray sample at volume-index point `q`: its TF colour `rgb`, its
  /// scalar `value`, the view ray's world direction (unit); `stream` picks its random numbers.
  virtual glm::vec3 shade(const glm::dvec3& q, float value, const glm::vec3& rgb, const glm::dvec3& rayDirection,
                          std::uint64_t stream) const = 0;
};
/// Made once per reference image from the request.
using SampleShadingFactory = std::unique_ptr<const SampleShading> (*)(const RenderRequest&, const ReferenceSettings&);

/// How a model's light factor is integrated.
enum class LightIntegral { One, Sphere, Cone, LightRay, DiskAndSphere };

struct LightDefinition {
  LightIntegral integral = LightIntegral::One;
  glm::dvec3 axis{0.0, 0.0, 1.0}; ///< unit, world: toward the light (or the camera)
  double cosHalfAngle = 1.0;      ///< of the cone or the disk light
  double lengthMm = 0;            ///< visibility ray length (LightRay: to the box)
  double ambient = 0;             ///< DiskAndSphere: weight of the sphere term
  bool blinnPhong = false;        ///< the factor scales the Blinn-Phong light (else the colour)
  bool opacityGradient = false;   ///< Blinn-Phong normal from the opacity (else the scalar) gradient
  /// Set: the reference renderer shades each sample by it (the factor above is unused, 1).
  SampleShadingFactory shading = nullptr;
  /// What else defines the light, for the truth bench's cache of references (sh-materials:
  /// the probe, its rotation, the materials).
  std::string key;
};

} // namespace tv::reference
