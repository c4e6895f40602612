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

Camera::PixelRays Camera::pixelRays(int width, int height) const {
  return PixelRays{eye, forward(), right(), trueUp(), std::tan(glm::radians(verticalFieldOfViewDeg) * 0.5),
                   double(width) / double(height), width, height};
}

Ray Camera::rayThroughPixel(double x, double y, int width, int height) const { return pixelRays(width, height)(x, y); }

} // namespace tv
