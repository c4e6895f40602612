#include "Rendering/FramingCamera.h"

#include <algorithm>
#include <cmath>

namespace tv {

Camera framingCamera(const Geometry& g, double azimuth, double elevation, double zoom) {
  const glm::dvec3 center = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  const double radius = 0.5 * glm::length(g.extent());
  const double fov = 30.0;
  return Camera::orbit(center, radius / std::sin(glm::radians(fov) * 0.5) / std::max(zoom, 1e-3), azimuth, elevation, fov);
}

} // namespace tv
