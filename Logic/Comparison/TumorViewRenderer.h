#pragma once
/// The two 3D views of TumorComparison (thesis 7.2-7.3), CPU ray casting over the context
/// volume (T1) and the tumor index on the same grid, on the ray-march core (Rendering/RayMarch.h,
/// the views' policies in TumorMarchPolicies.h).
///  - Tumor context view (TCV): rays that meet the axis-aligned box around the union of the
///    masks skip the context in front of it; inside the box only tumor is drawn, opaque, in
///    its overlap colour; a ray that meets no tumor in the box goes on through the context
///    behind it. Rays that miss the box see the context as usual.
///  - Tumor intersection closeup (TIC): two-level casting with a spherical lens. Outside the
///    lens, tumor is nearly transparent; inside it, the selected overlap regions are drawn
///    (at the table's opacity, opaque by default), the others not at all, and the colour
///    gathered outside is discarded when one is hit, while the depth of the
///    first outer hit is kept (outerDepth) for contour hints of the occluders. Nearest
///    filtering; black silhouettes and light-grey inner contours; SSAO with colour bleeding.
#include "Comparison/ComparisonState.h"
#include "Core/Image.h"
#include "Core/VoxelBox.h"
#include "Core/Progress.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/RenderResult.h"

#include <array>
#include <optional>

namespace tv {

struct ContextViewRequest {
  /// The context; restricted to the brain, it is the T1 masked by maskedVolume().
  const ImageF* context = nullptr;
  ContextClip clip;
  TransferFunction contextTf;
  const ImageU8* index = nullptr; ///< on the context's grid
  int timePoint = 0;
  VoxelBox box;                   ///< around the union of the shown masks
  Camera camera;
  int width = 256, height = 256;
  double stepMm = 0.5;
  BlinnPhongSettings phong;
  double surfaceOpacity = 0.5;           ///< accumulated opacity at which a ray records its depth and first hit
  double earlyTerminationOpacity = 0.99; ///< a ray stops once this much is accumulated (1 = never)
};

struct CloseupRequest {
  const ImageU8* index = nullptr;
  int timePoint = 0;
  std::array<bool, 8> selected{};    ///< regions not selected are not drawn inside the lens
  /// Inside the lens each region (overlap mode) or mask (mask mode: codes 1, 2, 4) is a
  /// surface of this opacity; a surface of opacity 1 ends the ray.
  std::array<double, 8> opacity{1, 1, 1, 1, 1, 1, 1, 1};
  /// false: mask mode - inside the lens each shown mask (ComparisonState::shownMasks) is its
  /// own surface in its mask colour (red, green, blue), entered wherever the ray enters it.
  bool overlapMode = true;
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 20;
  double outsideOpacityPerMm = 0.03; ///< tumor outside the lens (and unselected inside)
  VoxelBox box;                      ///< around all tumor of the time point (empty: no limit)
  /// The current axial slice as a semi-transparent plane within the lens (thesis 7.3): the
  /// patient axial plane at this LPS S coordinate (mm), whatever the volume's direction
  /// matrix, as the 2D axial view shows it; none when empty. Grey values of `context`
  /// windowed to [lo, hi].
  std::optional<double> axialPlaneMm;
  const ImageF* context = nullptr;
  double windowLo = 0, windowHi = 1, planeOpacity = 0.45;
  Camera camera;
  int width = 256, height = 256;
  double stepMm = 0.5;
  double earlyTerminationOpacity = 0.99; ///< a ray stops once this much is accumulated (1 = never)
  bool ssao = true;
};

struct CloseupResult {
  RenderResult image;
  std::vector<float> outerDepth; ///< depth of the first tumor hit outside the lens (+inf: none)
};

RenderResult renderContextView(const ContextViewRequest& request, EffectGraph& graph, ProgressReporter& progress = silentProgress());
CloseupResult renderCloseup(const CloseupRequest& request, ProgressReporter& progress = silentProgress());

/// Draws the lens's outline (the sphere's silhouette) in red over an image of `camera`.
void drawLensRing(RenderResult& image, const Camera& camera, const glm::dvec3& centre, double radiusMm);
/// The silhouette circle of a sphere in pixels: centre (x, y) and radius; radius 0 when the
/// eye is inside the sphere or it is behind the camera.
glm::dvec3 projectedSphere(const Camera& camera, int width, int height, const glm::dvec3& centre, double radiusMm);

} // namespace tv
