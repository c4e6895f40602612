#pragma once
/// A rigid transform of LPS points, p' = rotation * p + translation.
/// Convention (DESIGN.md): a registration result maps points of the fixed space to the
/// moving space, as ITK and 3D Slicer read transform files.
#include <glm/glm.hpp>

#include <string>

namespace tv {

struct RigidTransform {
  glm::dmat3 rotation{1.0};
  glm::dvec3 translation{0.0};

  glm::dvec3 apply(const glm::dvec3& p) const { return rotation * p + translation; }
  RigidTransform inverse() const;
  /// (a.then(b)).apply(p) == b.apply(a.apply(p))
  RigidTransform then(const RigidTransform& next) const;

  /// Rotation about `center` by Euler angles (radians) in ITK's Euler3DTransform order
  /// (ZXY: R = Rz * Rx * Ry), then translation.
  static RigidTransform fromEuler(const glm::dvec3& anglesRadians, const glm::dvec3& center,
                                  const glm::dvec3& translation);
};

/// Writes `transform` as an ITK transform file (.tfm text or .h5), readable by ITK and Slicer.
void writeItkTransform(const RigidTransform& transform, const std::string& path);
/// Reads a rigid/affine ITK transform file; throws InputError if it is not one.
RigidTransform readItkTransform(const std::string& path);

} // namespace tv
