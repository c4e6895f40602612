#include "Rendering/Reference/AnalyticScenes.h"

#include <cmath>
#include <functional>

namespace tv::reference {

namespace {

/// Material 100 where `inside` (a signed distance in mm, negative inside) and 0 outside,
/// blended over about a millimetre.
ImageF sampled(std::size_t nx, std::size_t ny, std::size_t nz, const std::function<double(glm::dvec3)>& signedDistance) {
  Geometry g;
  g.size = {nx, ny, nz};
  ImageF v(g);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        v.voxels[v.index(i, j, k)] = float(50.0 * (1.0 - std::tanh(2.0 * signedDistance(glm::dvec3(i, j, k)))));
  return v;
}

} // namespace

TransferFunction analyticTransferFunction() {
  TransferFunction tf;
  tf.color = {{0, glm::dvec3(0.9)}, {100, glm::dvec3(0.9)}};
  tf.opacity = {{0, 0.0}, {40, 0.0}, {60, 1.0}, {100, 1.0}};
  return tf;
}

glm::dvec3 AnalyticScene::centre() const {
  if (name == "ball") return glm::dvec3(23.5);
  return glm::dvec3(23.5, 23.5, 16.0);
}

RenderRequest AnalyticScene::request() const {
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction = analyticTransferFunction();
  const Geometry& g = volume.geometry;
  const glm::dvec3 middle = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  // The ball from the side; the slab from above at 40 degrees, so the pit's floor is seen.
  r.camera = name == "ball" ? Camera::orbit(middle, 140, 20, 10) : Camera::orbit(middle, 140, 20, 50);
  RenderLight light{-30, 30, glm::dvec3(1.0), 1.0};
  r.lights = {light};
  r.width = r.height = 96;
  return r;
}

AnalyticScene smoothBall() {
  return {"ball", sampled(48, 48, 48, [](glm::dvec3 p) { return glm::length(p - glm::dvec3(23.5)) - 14.0; })};
}

AnalyticScene slabWithPit() {
  const glm::dvec3 pit(23.5, 23.5, 16.0);
  return {"slab-with-pit", sampled(48, 48, 32, [pit](glm::dvec3 p) {
            const double slab = p.z - 16.0;                  // below the top face: negative
            const double hole = 7.0 - glm::length(p - pit);  // outside the pit: negative
            return std::max(slab, hole);                     // material minus the pit
          })};
}

std::vector<AnalyticScene> analyticScenes() {
  std::vector<AnalyticScene> scenes;
  scenes.push_back(smoothBall());
  scenes.push_back(slabWithPit());
  return scenes;
}

} // namespace tv::reference
