#pragma once
/// The camera that frames a volume: `tumorvis render`, the Python module's render(), the
/// comparison's context view, the illumination lab, the accuracy bench and the benchmarks.
#include "Core/Geometry.h"
#include "Rendering/Camera.h"

namespace tv {

/// The camera that frames the whole volume box from (azimuth, elevation) in degrees (see
/// Camera::orbit), 30° field of view, `zoom` > 1 closer.
Camera framingCamera(const Geometry& geometry, double azimuthDeg, double elevationDeg, double zoom = 1.0);

} // namespace tv
