#include "Rendering/Camera.h"

#include <cmath>

namespace tv {

Camera Camera::orbit(const glm::dvec3& center, double distance, double azimuthDeg, double elevationDeg, double fov) {
  const double az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
  // Direction from the centre to the eye; (0, 0) is anterior (-y).
  const glm::dvec3 toEye(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  Camera c;
  c.target = center;
  c.eye = center + toEye * distance;
  // Superior up, tilted with the elevation so it stays perpendicular to the view.
  c.up = glm::dvec3(-std::sin(az) * std::sin(el), std::cos(az) * std::sin(el), std::cos(el));
  c.verticalFieldOfViewDeg = fov;
  return c;
}

Ray Camera::rayThroughPixel(double x, double y, int width, int height) const {
  const double tanHalf = std::tan(glm::radians(verticalFieldOfViewDeg) * 0.5);
  const double aspect = double(width) / double(height);
  const double u = (2.0 * (x + 0.5) / width - 1.0) * tanHalf * aspect;
  const double v = (1.0 - 2.0 * (y + 0.5) / height) * tanHalf;
  Ray r;
  r.origin = eye;
  r.direction = glm::normalize(forward() + right() * u + trueUp() * v);
  return r;
}

} // namespace tv
