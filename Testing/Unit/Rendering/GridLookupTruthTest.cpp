// Spherical-harmonics and dynamic ambient occlusion shading against the brute-force
// reference (issue 21): the grid read outside the surface times the near field at the
// sample (GridLookupShading.h) has the reference's brightness and contrast, where the grid
// alone was about 3x too bright inside the skin. On the analytic scenes (ball, slab with a
// pit) and the Colin27 face; the old shading (the grid alone) fails every bound below
// (its figures are in the comments, measured with the same test on main 9d7c729).
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/AnalyticScenes.h"
#include "Rendering/Reference/ReferenceRenderer.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <vector>

using namespace tv;
using namespace tv::reference;

namespace {

/// Mean and relative contrast (standard deviation / mean) of the red channel over the pixels
/// both images cover (alpha above 0.5 in each): brightness and flatness, independent of the
/// background.
struct Brightness {
  double mean = 0, contrast = 0;
};
Brightness brightness(const RenderResult& image, const RenderResult& mask) {
  double sum = 0, squares = 0;
  int n = 0;
  for (std::size_t p = 0; p < image.color.size(); ++p) {
    if (image.color[p].a < 0.5f || mask.color[p].a < 0.5f) continue;
    const double red = image.color[p].r;
    sum += red, squares += red * red, ++n;
  }
  if (n == 0) return {};
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean)) / std::max(1e-9, mean)};
}

struct Comparison {
  double rmse = 0;
  Brightness model, truth;
};

/// The model's image and the reference's (64 directions, 0.5 mm steps: noise below 0.01).
Comparison compare(RenderRequest r, const char* what) {
  ReferenceSettings s;
  s.directions = 64;
  s.viewStepMm = 0.5;
  s.visibilityStepMm = 0.5;
  r.rayCast.stepMm = 0.5;
  const RenderResult truth = renderReference(r, s);
  EffectGraph graph;
  const RenderResult image = renderVolume(r, graph);
  Comparison c{rmse(image, truth), brightness(image, truth), brightness(truth, image)};
  std::printf("%-34s %-20s rmse %.3f  mean %.3f vs %.3f  contrast %.2f vs %.2f\n", what, modelInfo(r.model).name, c.rmse,
              c.model.mean, c.truth.mean, c.model.contrast, c.truth.contrast);
  return c;
}

RenderRequest colin27Face(const ImageF& volume, IlluminationModel model) {
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction = TransferFunction::load("t1-skin");
  r.model = model;
  r.camera = framingCamera(volume.geometry, 30, 15); // the gallery's view and light
  r.lights = lightsFor(model, {RenderLight{-40, 30, glm::dvec3(1.0), 1.0}}, r.camera);
  r.width = r.height = 48;
  return r;
}

/// Both analytic scenes at 48x48: RMSE below `rmseBound`, mean brightness below `meanRatio`
/// times the reference's (and above 1 / meanRatio of it).
void expectAnalyticScenes(IlluminationModel model, double rmseBound, double meanRatio) {
  for (const AnalyticScene& scene : analyticScenes()) {
    RenderRequest r = scene.request();
    r.model = model;
    r.width = r.height = 48;
    const Comparison c = compare(r, scene.name.c_str());
    EXPECT_LT(c.rmse, rmseBound) << scene.name;
    EXPECT_LT(c.model.mean / c.truth.mean, meanRatio) << scene.name;
    EXPECT_GT(c.model.mean / c.truth.mean, 1.0 / meanRatio) << scene.name;
  }
}

/// The Colin27 gallery view: RMSE below `rmseBound`, mean within `meanTolerance` of the
/// reference's (relative), contrast within 0.1.
void expectColin27Face(IlluminationModel model, double rmseBound, double meanTolerance) {
  const ImageF volume = readNiftiFloat(TUMORVIS_CH2_PATH);
  const Comparison c = compare(colin27Face(volume, model), "colin27 gallery view 48x48");
  EXPECT_LT(c.rmse, rmseBound);
  EXPECT_NEAR(c.model.mean / c.truth.mean, 1.0, meanTolerance);
  EXPECT_NEAR(c.model.contrast, c.truth.contrast, 0.1);
}

} // namespace

// Figures (48x48, 64 directions, 0.5 mm steps; new / old shading / reference), measured on
// a loaded 2-core VM, deterministic:
//   spherical-harmonics  ball  RMSE 0.023 / 0.182, mean red 0.377 / 0.836 / 0.314
//                        slab  RMSE 0.021 / 0.258, mean red 0.349 / 0.738 / 0.336
//   ambient-occlusion    ball  RMSE 0.064 / 0.163, mean red 0.375 / 0.677 / 0.192
//                        slab  RMSE 0.066 / 0.228, mean red 0.225 / 0.489 / 0.181
// The analytic scenes are opaque (1 per mm: alpha 1) behind a 0.2 mm edge: the first view
// sample with any opacity lies up to a step inside the wall, and what it sees depends on the
// first visibility step - the reference's step bias. Toward one light (SH's disk) the near
// field is exact; for the sphere (AO) the E2 factor counts every direction of the hemisphere
// as the normal's, where the reference's oblique rays from that sample hit the wall: AO stays
// about 2x bright on them (1.3x on the semi-opaque skin below).
TEST(GridLookupTruth, Spherical_harmonics_on_the_analytic_scenes_has_the_references_brightness) {
  expectAnalyticScenes(IlluminationModel::SphericalHarmonics, 0.05, 1.3);
}

TEST(GridLookupTruth, Ambient_occlusion_on_the_analytic_scenes_is_closer_to_the_reference) {
  expectAnalyticScenes(IlluminationModel::AmbientOcclusion, 0.1, 2.2);
}

// The gallery's view of Colin27 (t1-skin, view 30,15, light -40,30), 48x48: the skin is
// semi-opaque (0.6-0.8 per mm), the case the near field is for.
//   spherical-harmonics  RMSE 0.014 / 0.158, mean red 0.261 / 0.595 / 0.240, contrast 0.45 / 0.18 / 0.46
//   ambient-occlusion    RMSE 0.024 / 0.126, mean red 0.199 / 0.441 / 0.152, contrast 0.28 / 0.10 / 0.25
TEST(GridLookupTruth, The_Colin27_face_in_spherical_harmonics_is_not_washed_out) {
  expectColin27Face(IlluminationModel::SphericalHarmonics, 0.04, 0.15);
}

TEST(GridLookupTruth, The_Colin27_face_in_ambient_occlusion_has_the_references_brightness) {
  expectColin27Face(IlluminationModel::AmbientOcclusion, 0.05, 0.4);
}
