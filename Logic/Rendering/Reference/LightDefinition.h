#pragma once
/// The light an illumination model approximates, as the brute-force reference integrates it
/// (ReferenceLighting.h's table). Each model's descriptor says its own (ModelDescriptor::reference),
/// so the reference and the truth bench never ask which model a request is.
#include <glm/glm.hpp>

namespace tv::reference {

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
};

} // namespace tv::reference
