#pragma once
/// Perspective pinhole camera in LPS world millimetres.
#include <glm/glm.hpp>

namespace tv {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, 1.0}; ///< unit length
};

struct Camera {
  glm::dvec3 eye{0.0, -500.0, 0.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 0.0, 1.0};
  double verticalFieldOfViewDeg = 30.0;

  /// Orbit around `center`: azimuth about the superior (+z) axis, elevation toward it, in
  /// degrees; (0, 0) looks at the face (from anterior, -y in LPS) with superior up.
  static Camera orbit(const glm::dvec3& center, double distanceMm, double azimuthDeg, double elevationDeg,
                      double verticalFieldOfViewDeg = 30.0);

  /// The ray through the centre of pixel (x, y) of a width x height image (y down).
  Ray rayThroughPixel(double x, double y, int width, int height) const;
  /// The camera basis for one image size, so per-pixel rays cost a few multiply-adds.
  struct PixelRays {
    glm::dvec3 eye, forward, right, up;
    double tanHalf, aspect;
    int width, height;
    Ray operator()(double x, double y) const {
      const double u = (2.0 * (x + 0.5) / width - 1.0) * tanHalf * aspect;
      const double v = (1.0 - 2.0 * (y + 0.5) / height) * tanHalf;
      return Ray{eye, glm::normalize(forward + right * u + up * v)};
    }
  };
  PixelRays pixelRays(int width, int height) const;
  glm::dvec3 forward() const { return glm::normalize(target - eye); }
  glm::dvec3 right() const { return glm::normalize(glm::cross(forward(), up)); }
  glm::dvec3 trueUp() const { return glm::cross(right(), forward()); }
};

} // namespace tv
