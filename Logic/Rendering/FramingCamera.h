#pragma once
/// The camera `tumorvis render` and the Python module's render() frame a volume with.
#include "Core/Geometry.h"
#include "Rendering/Camera.h"

namespace tv {

/// The camera that frames the whole volume box from (azimuth, elevation) in degrees (see
/// Camera::orbit), 30° field of view, `zoom` > 1 closer.
Camera framingCamera(const Geometry& geometry, double azimuthDeg, double elevationDeg, double zoom = 1.0);

} // namespace tv
