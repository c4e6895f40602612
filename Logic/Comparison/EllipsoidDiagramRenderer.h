#pragma once
/// The ellipsoid diagram (thesis figure 7.6) rendered on the CPU, so it needs no display:
/// analytic ray-ellipsoid intersection, the front surfaces of all ellipsoids a ray meets
/// composited front to back in depth order (per-pixel sorted transparency, each ellipsoid
/// with its own opacity), headlight Phong, the screen-space ambient occlusion of
/// Rendering/ScreenSpace on the nearest surface's depth (darkening the creases where
/// ellipsoids meet), and the lens's red ring. Surface points inside the lens take their
/// mask's colour, points outside it grey. Black background; depth is that of the nearest
/// surface (mm from the eye).
#include "Core/Progress.h"
#include "Rendering/Camera.h"
#include "Rendering/RenderResult.h"
#include "Tumor/MinimumVolumeEllipsoid.h"

#include <optional>
#include <vector>

namespace tv {

struct EllipsoidDiagramItem {
  Ellipsoid ellipsoid; ///< centre, radii and axes are used
  int mask = 1;        ///< 1 T1, 2 T2, 4 PET: the colour inside the lens
  double opacity = 0.5;
};

struct EllipsoidDiagramRequest {
  std::vector<EllipsoidDiagramItem> ellipsoids;
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 0; ///< 0: no lens (every surface in colour, no ring)
  Camera camera;
  int width = 256, height = 256;
  bool ssao = true;
  double ssaoRadiusPx = 0; ///< 0: 4 % of the smaller image side
  bool lensRing = true;
};

/// Where a ray enters and leaves an ellipsoid (distances along the unit direction; enter <
/// exit, either may be negative), or nothing when it misses.
struct EllipsoidSpan {
  double enter = 0, exit = 0;
};
std::optional<EllipsoidSpan> intersectEllipsoid(const Ellipsoid& ellipsoid, const Ray& ray);
/// Outward unit normal of the ellipsoid's surface at a point on it.
glm::dvec3 ellipsoidNormal(const Ellipsoid& ellipsoid, const glm::dvec3& point);

/// Opacity by mask before the overlap table's slider: the large T2 masks the most
/// transparent, so the others show through.
double defaultEllipsoidOpacity(int mask);

/// Rows in parallel; throws Cancelled when asked.
RenderResult renderEllipsoidDiagram(const EllipsoidDiagramRequest& request, ProgressReporter& progress = silentProgress());

} // namespace tv
