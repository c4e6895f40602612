#include "Rendering/FramingCamera.h"

#include <algorithm>
#include <cmath>

namespace tv {

Camera framingCamera(const Geometry& g, double azimuth, double elevation, double zoom) {
  // The bounding sphere of the voxel centres just fills the field of view at zoom 1.
  const double radius = 0.5 * glm::length(g.extent());
  const double fov = 30.0;
  return Camera::orbit(g.centre(), radius / std::sin(glm::radians(fov) * 0.5) / std::max(zoom, 1e-3), azimuth, elevation, fov);
}

} // namespace tv
