// Dynamic ambient occlusion against the brute-force reference (issue 21): no ring banding on
// a smooth convex surface, a pit darker than the flat part as the reference has it, and the
// Colin27 face within a stated RMSE of the reference image.
#include "Fixtures/TestFixtures.h"

#include "IO/NiftiIO.h"
#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/Reference/AnalyticScenes.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/Reference/ReferenceRenderer.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tv;
using namespace tv::reference;

namespace {

struct Dao {
  LocalHistograms histograms;
  std::vector<float> table;
  float at(const glm::dvec3& p) const { return histograms.visibility(glm::vec3(p), table); }
};

Dao buildDao(const RenderRequest& r) {
  const ImageF& v = *std::get<const ImageF*>(r.volume);
  Dao d{LocalHistograms::build(v, r.ambientOcclusion), {}};
  d.table = d.histograms.visibilityTable(referenceTable(r));
  return d;
}

/// Directions spread over the sphere (spherical Fibonacci), 2.5 mm outside the ball: where
/// the renderer reads the AO grid for the surface (one grid spacing, 2 mm, outside it).
std::vector<glm::dvec3> aroundTheBall(const AnalyticScene& ball, int count) {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count, s = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
    points.push_back(ball.centre() + 16.5 * glm::dvec3(s * std::cos(phi), s * std::sin(phi), z));
  }
  return points;
}

} // namespace

TEST(AmbientOcclusionTruth, A_smooth_ball_is_occluded_uniformly_all_around_without_rings) {
  // Convex: every point at one distance from the surface sees the same. Tolerance: 0.025 of
  // visibility spread, what trilinear interpolation of a 2 mm grid leaves of a visibility
  // that changes by 0.07 per mm there (measured: 0.019; the 128-cluster build: see below).
  const AnalyticScene ball = smoothBall();
  RenderRequest r = ball.request();
  r.model = IlluminationModel::AmbientOcclusion;
  const Dao dao = buildDao(r);
  float lo = 1.f, hi = 0.f;
  for (const glm::dvec3& p : aroundTheBall(ball, 200)) lo = std::min(lo, dao.at(p)), hi = std::max(hi, dao.at(p));
  EXPECT_LT(hi - lo, 0.025f) << lo << " " << hi;
  // And the level is the reference's (one point: the sphere is uniform there too), within
  // the max-over-layers estimator's error on a convex surface (stated: 0.05; measured 0.03).
  ReferenceSettings s;
  s.directions = 1024;
  const double truth = referenceLight(r, aroundTheBall(ball, 1)[0], s);
  EXPECT_NEAR(0.5 * (lo + hi), truth, 0.05);
  // The former default (128 clusters) quantised the same surface into bands.
  r.ambientOcclusion.clusters = 128;
  const Dao clustered = buildDao(r);
  float clo = 1.f, chi = 0.f;
  for (const glm::dvec3& p : aroundTheBall(ball, 200)) clo = std::min(clo, clustered.at(p)), chi = std::max(chi, clustered.at(p));
  EXPECT_GT(chi - clo, hi - lo) << clo << " " << chi;
}

TEST(AmbientOcclusionTruth, The_floor_of_a_pit_is_darker_than_the_flat_surface_as_in_the_reference) {
  const AnalyticScene slab = slabWithPit();
  RenderRequest r = slab.request();
  r.model = IlluminationModel::AmbientOcclusion;
  const Dao dao = buildDao(r);
  const glm::dvec3 floor = slab.centre() + glm::dvec3(0, 0, -7.0 + 1.5), flat(6, 6, 17.5);
  ReferenceSettings s;
  s.directions = 1024;
  const double truthFloor = referenceLight(r, floor, s), truthFlat = referenceLight(r, flat, s);
  ASSERT_LT(truthFloor, truthFlat - 0.1); // the scene does what it is for
  EXPECT_LT(dao.at(floor), dao.at(flat) - 0.1);
  // Each within 0.1 of the reference (the estimator's stated error on these shapes).
  EXPECT_NEAR(dao.at(floor), truthFloor, 0.1);
  EXPECT_NEAR(dao.at(flat), truthFlat, 0.1);
}

TEST(AmbientOcclusionTruth, The_Colin27_face_is_within_the_stated_RMSE_of_the_reference) {
  const ImageF volume = readNiftiFloat(TUMORVIS_CH2_PATH);
  RenderRequest r;
  r.volume = &volume;
  r.transferFunction = TransferFunction::load("t1-skin");
  const Geometry& g = volume.geometry;
  const glm::dvec3 centre = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  r.camera = Camera::orbit(centre, 0.5 * glm::length(g.extent()) / std::sin(glm::radians(15.0)), 0, 0);
  r.width = r.height = 48;
  r.model = IlluminationModel::AmbientOcclusion;
  ReferenceSettings s;
  s.directions = 64;
  s.viewStepMm = 0.5;
  s.visibilityStepMm = 0.5;
  const RenderResult truth = renderReference(r, s);
  EffectGraph graph;
  const RenderResult exact = renderVolume(r, graph);
  r.ambientOcclusion.clusters = 128;
  EffectGraph clusteredGraph;
  const RenderResult clustered = renderVolume(r, clusteredGraph);
  // Stated RMSE: 0.13 (measured 0.116 at 48x48, 64 + 4x64 directions: the reference's own
  // noise is below 0.005) when the renderer read the AO grid alone, one grid spacing outside
  // the surface: 3x too bright in the semi-opaque skin. With the near field at the sample
  // (GridLookupShading.h) it is far below this bound (GridLookupTruthTest states its own).
  const double error = rmse(exact, truth);
  EXPECT_LT(error, 0.13) << "RMSE against the reference";
  EXPECT_LE(error, rmse(clustered, truth));
}

