// Image regression: renders of a synthetic scene against baselines in Testing/Baselines,
// each with its tolerance in NAME.json next to it (Fixtures/ImageBaseline.h).
// TUMORVIS_UPDATE_BASELINES=1 rewrites the baselines and fails: review, then rerun.
#include "Fixtures/ImageBaseline.h"
#include "Fixtures/TestFixtures.h"

#include "IO/PngIO.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace tv;

namespace {

ImageF scene() {
  // A ball resting on a slab, with a softer shell: opaque and translucent material.
  const Geometry g = test::makeGeometry(48, 48, 48, {1, 1, 1}, {-24, -24, -24});
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const double r = std::hypot(double(i) - 24, double(j) - 24, double(k) - 28);
    if (k < 10) return 100.f;
    if (r < 10) return 100.f;
    if (r < 14) return 40.f;
    return 0.f;
  });
}

void compareWithBaseline(const RenderResult& result, const std::string& name) {
  test::expectMatchesBaseline(RgbImage{result.width, result.height, toSrgb8(result)}, TUMORVIS_BASELINE_DIR, name);
}

RenderRequest request(const ImageF& volume) {
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction.color = {{0, glm::dvec3(0.9, 0.6, 0.4)}, {40, glm::dvec3(0.3, 0.6, 0.9)}, {100, glm::dvec3(0.95, 0.9, 0.85)}};
  r.transferFunction.opacity = {{0, 0.0}, {20, 0.0}, {40, 0.05}, {80, 0.6}, {100, 0.95}};
  r.camera = Camera::orbit(glm::dvec3(0, 0, 0), 130, 35, 25);
  r.width = r.height = 96;
  return r;
}

} // namespace

TEST(ImageRegression, Phong_scene_matches_its_baseline) {
  const ImageF v = scene();
  EffectGraph graph;
  compareWithBaseline(renderVolume(request(v), graph), "phong_ball_on_slab");
}

TEST(ImageRegression, Unshaded_scene_with_screen_space_passes_matches_its_baseline) {
  const ImageF v = scene();
  RenderRequest r = request(v);
  r.model = IlluminationModel::None;
  r.screenSpace.ssao = r.screenSpace.depthDarkening = r.screenSpace.contours = true;
  EffectGraph graph;
  compareWithBaseline(renderVolume(r, graph), "unshaded_screen_space_ball_on_slab");
}
