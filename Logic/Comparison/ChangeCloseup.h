#pragma once
/// The change closeup of TumorComparison (thesis 7.3.4): the ChangeSurface of one mask
/// between two time points, each point coloured by its signed change (ChangeColourMap:
/// growth warm, shrinkage cool), seen with the closeup's camera and limited by its lens
/// (surface outside the sphere is cut away, so the lens opens the view into the tumor).
/// Options: arrows of the matched vectors (from the first time point's surface to the
/// second's, length = distance, thinned to one per `arrowSpacingMm`, longest kept first),
/// a height map (the change, smoothed over the mesh, as a displacement along the normal,
/// times `exaggeration`) and
/// the intersection's skeleton as a thin line. Rasterised on the CPU: the project has no
/// offscreen OpenGL context (the CLI runs without a display), and a mesh is what this view
/// shows. Deterministic: the same request gives the same pixels.
#include "Comparison/ChangeSurface.h"
#include "Core/Progress.h"
#include "IO/PngIO.h"
#include "Rendering/Camera.h"
#include "Rendering/RenderResult.h"

#include <memory>
#include <optional>

namespace tv {

struct ChangeCloseupRequest {
  std::shared_ptr<const ChangeSurface> surface;
  Camera camera;
  int width = 256, height = 256;
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 20;
  bool lensLimits = true;
  double rangeMm = 0; ///< colour scale ±range; 0: niceChangeRange of the change's maximum
  bool arrows = false;
  double arrowSpacingMm = 4;
  std::size_t maxArrows = 300;
  bool heightMap = false;
  double exaggeration = 2;
  bool skeleton = false;
  bool ssao = true;
};

/// What the view shows under one pixel.
struct ChangeHover {
  double signedMm = 0;           ///< NaN: not measurable (one time point empty)
  glm::dvec3 motion{0.0};        ///< unit direction the surface moved from the first to the second time point
  glm::dvec3 world{0.0};         ///< the surface point (LPS mm, undisplaced in the height map)
  glm::ivec3 voxel{0};           ///< the tumor index voxel nearest to it
};

struct ChangeCloseupResult {
  RenderResult image;            ///< linear premultiplied RGBA; arrows, skeleton and lens ring drawn
  std::vector<float> signedMm;   ///< per pixel; NaN where no surface or not measurable
  std::vector<glm::vec3> motion; ///< per pixel
  std::vector<glm::vec3> surfacePoint; ///< per pixel, undisplaced
  double rangeMm = 1;
  std::size_t arrowsDrawn = 0;
  /// The readout at pixel (x, y) of the image; none where no surface is drawn.
  std::optional<ChangeHover> at(int x, int y) const;
  Geometry grid; ///< of the tumor index (voxel of the readout)
};

/// Throws InputError without a surface; Cancelled when asked (between bands of rows).
ChangeCloseupResult renderChangeCloseup(const ChangeCloseupRequest& request, ProgressReporter& progress = silentProgress());
/// sRGB over black with the colour bar burnt in (headless PNGs, the workstation's view).
RgbImage changeCloseupImage(const ChangeCloseupResult& result);

} // namespace tv
