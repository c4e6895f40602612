// TumorComparison logic: the ring diagram against the statistics it draws, the TCV and TIC
// rules on synthetic scenes, and the scripted module API on the sample study.
#include "Fixtures/TestFixtures.h"

#include "Comparison/TumorComparison.h"
#include "IO/StudyManifest.h"
#include "Lab/IlluminationLab.h"
#include "Tumor/StudyTumorIndex.h"
#include "Fixtures/SampleStudyFixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace tv;

namespace {

TimePointOverlap statisticsOf(std::array<std::int64_t, 8> regions) {
  TimePointOverlap s;
  for (int c = 1; c < 8; ++c) {
    s.regions[std::size_t(c)].voxels = regions[std::size_t(c)];
    for (int m = 0; m < 3; ++m)
      if (c & (1 << m)) s.masks[std::size_t(m)].voxels += regions[std::size_t(c)];
  }
  return s;
}

} // namespace

TEST(RingDiagram, Segment_angles_follow_region_sizes_and_coloured_areas_follow_mask_sizes) {
  const TimePointOverlap s = statisticsOf({0, 500, 300, 120, 200, 60, 90, 40});
  const RingDiagram ring = RingDiagram::overlaps(s, 2.0);
  double around = 0;
  for (int c : {1, 2, 3, 4, 5, 6}) around += double(s.regions[std::size_t(c)].voxels);
  std::array<double, 8> angle{};
  std::array<double, 3> area{};
  for (const RingBand& b : ring.bands) {
    EXPECT_LE(b.outerRadius, 2.0 + 1e-12);
    if (b.code == 7) {
      for (double& a : area) a += b.area() / 3.0; // the disc counts a third for each mask
      continue;
    }
    if (b.mask == (b.code & -b.code)) angle[std::size_t(b.code)] = b.endRad - b.startRad; // the sector's first band
    area[std::size_t(b.mask == 1 ? 0 : b.mask == 2 ? 1 : 2)] += b.area();
  }
  double sum = 0;
  for (int c : {1, 2, 3, 4, 5, 6}) {
    EXPECT_NEAR(angle[std::size_t(c)], 2 * M_PI * double(s.regions[std::size_t(c)].voxels) / around, 1e-12) << c;
    sum += angle[std::size_t(c)];
  }
  EXPECT_NEAR(sum, 2 * M_PI, 1e-12);
  for (int m = 0; m < 3; ++m)
    EXPECT_NEAR(area[std::size_t(m)] / double(s.masks[std::size_t(m)].voxels), area[0] / double(s.masks[0].voxels), 1e-9) << m;
  // The outermost band reaches the full radius, and a click in a band finds its region.
  double outer = 0;
  for (const RingBand& b : ring.bands) outer = std::max(outer, b.outerRadius);
  EXPECT_NEAR(outer, 2.0, 1e-12);
  for (const RingBand& b : ring.bands) {
    const double a = 0.5 * (b.startRad + b.endRad), r = 0.5 * (b.innerRadius + b.outerRadius);
    ASSERT_EQ(ring.codeAt(r * std::cos(a), r * std::sin(a)), b.code);
  }
  EXPECT_FALSE(ring.codeAt(2.5, 0).has_value());
}

TEST(RingDiagram, Mask_mode_has_one_sector_per_mask) {
  const TimePointOverlap s = statisticsOf({0, 500, 300, 120, 0, 0, 0, 0});
  const RingDiagram ring = RingDiagram::masks(s, 1.0);
  ASSERT_EQ(ring.bands.size(), 2u); // no PET
  EXPECT_NEAR(ring.bands[0].endRad - ring.bands[0].startRad, 2 * M_PI * 620.0 / 1040.0, 1e-12);
}

namespace {

/// Context: a faint uniform volume with an opaque slab at k 4..6 (in front of the camera
/// looking up +k) and another at k 40..42 (behind). Tumor: a T1 cube at the centre and a
/// PET voxel off to the side, so the union box is wider than the cube.
struct Scene {
  ImageF context;
  ImageU8 index;
  Scene()
      : context(test::makeVolume(test::makeGeometry(40, 40, 48, {1, 1, 1}),
                                 [](std::size_t, std::size_t, std::size_t k) { return (k >= 4 && k <= 6) || k >= 40 ? 250.f : 10.f; })),
        index(test::makeGeometry(40, 40, 48, {1, 1, 1}), 0) {
    for (std::size_t k = 20; k < 26; ++k)
      for (std::size_t j = 17; j < 23; ++j)
        for (std::size_t i = 17; i < 23; ++i) index.at(i, j, k) = 1;
    index.at(5, 20, 22) = 4;
  }
};

Camera lookingUp(double x, double y) {
  Camera c;
  c.eye = glm::dvec3(x, y, -200);
  c.target = glm::dvec3(x, y, 0);
  c.up = glm::dvec3(0, -1, 0);
  c.verticalFieldOfViewDeg = 0.2;
  return c;
}

} // namespace

TEST(TumorContextView, Context_in_front_of_the_box_is_skipped_tumor_is_opaque_and_empty_box_rays_see_the_context_behind) {
  Scene scene;
  ContextViewRequest r;
  r.context = &scene.context;
  r.contextTf.color = {{0, glm::dvec3(0.5)}, {255, glm::dvec3(0.5)}};
  r.contextTf.opacity = {{0, 0.0}, {100, 0.0}, {250, 1.0}};
  r.index = &scene.index;
  r.box = boundingBoxOf(scene.index, 7);
  EXPECT_EQ(r.box.lo[0], 5);
  EXPECT_EQ(r.box.hi[2], 25);
  r.width = r.height = 1;
  EffectGraph graph;
  // Through the cube: the opaque slab in front (k 4..6) is outside the box and skipped.
  r.camera = lookingUp(20, 20);
  RenderResult hit = renderContextView(r, graph);
  EXPECT_FLOAT_EQ(hit.color[0].a, 1.f);
  EXPECT_GT(hit.color[0].r, 0.3f);
  EXPECT_FLOAT_EQ(hit.color[0].g, 0.f); // red: T1 only
  EXPECT_NEAR(hit.depth[0], 200 + 19.5, 0.5);
  // Through the box but no tumor: the ray goes on to the opaque context behind (k >= 40).
  r.camera = lookingUp(12, 20);
  RenderResult through = renderContextView(r, graph);
  EXPECT_GT(through.color[0].a, 0.9f);
  EXPECT_NEAR(through.color[0].r, through.color[0].g, 1e-6); // grey context
  EXPECT_NEAR(through.depth[0], 240, 1.5);
  // Missing the box: the context as usual, the front slab first.
  r.camera = lookingUp(2, 2);
  RenderResult outside = renderContextView(r, graph);
  EXPECT_NEAR(outside.depth[0], 204, 1.5);
}

TEST(TumorIntersectionCloseup, Selected_regions_in_the_lens_are_opaque_and_discard_what_lies_in_front) {
  Scene scene;
  // A PET layer in front of the cube (outside the lens) would tint the view of the cube.
  for (std::size_t j = 10; j < 30; ++j)
    for (std::size_t i = 10; i < 30; ++i) scene.index.at(i, j, 12) = 4;
  CloseupRequest r;
  r.index = &scene.index;
  r.selected[1] = true;
  r.lensCentre = glm::dvec3(20, 20, 22);
  r.lensRadiusMm = 6;
  r.camera = lookingUp(20, 20);
  r.width = r.height = 1;
  r.ssao = false;
  CloseupResult selected = renderCloseup(r);
  EXPECT_FLOAT_EQ(selected.image.color[0].a, 1.f);
  EXPECT_FLOAT_EQ(selected.image.color[0].b, 0.f); // the blue occluder's colour is discarded
  EXPECT_GT(selected.image.color[0].r, 0.3f);
  EXPECT_NEAR(selected.outerDepth[0], 212, 0.5); // but its depth is kept for contour hints
  r.selected[1] = false; // deselected: only faint tumor colour
  CloseupResult none = renderCloseup(r);
  EXPECT_LT(none.image.color[0].a, 0.5f);
  EXPECT_FALSE(std::isfinite(none.image.depth[0]));
  // The axial plane (S = 22 mm, k = 22 on this identity grid, inside the lens) seen from above: with every region deselected
  // it is the nearest thing the ray meets, and lays the context's grey over the faint tumor.
  r.axialPlaneMm = 22;
  r.context = &scene.context;
  r.windowLo = 0;
  r.windowHi = 20; // the faint context (10) is mid-grey
  r.camera.eye = glm::dvec3(20, 20, 200);
  r.camera.target = glm::dvec3(20, 20, 0);
  r.camera.up = glm::dvec3(0, 1, 0);
  const CloseupResult withPlane = renderCloseup(r);
  r.axialPlaneMm.reset();
  const CloseupResult without = renderCloseup(r);
  EXPECT_GT(withPlane.image.color[0].g, without.image.color[0].g + 0.1f); // grey over red adds green
  EXPECT_NEAR(withPlane.image.color[0].g, 0.45f * 0.5f, 0.05f);
  // Outside the lens the same region is not opaque even when selected.
  r.selected[1] = true;
  r.lensCentre = glm::dvec3(20, 20, 40);
  EXPECT_LT(renderCloseup(r).image.color[0].a, 0.5f);
}

TEST(TumorComparisonModule, Scripted_session_on_the_sample_study) {
  test::TempFolder folder;
  const std::string study = (folder / "study");
  test::writeSampleStudy(study);
  TumorComparison module;
  module.loadStudy(study, study + "/truth");
  ASSERT_TRUE(module.loaded());
  // The ring sizes are the true region sizes of the sample study.
  nlohmann::json truth;
  std::ifstream(study + "/truth.json") >> truth;
  const RingDiagram ring = module.ring();
  std::array<std::int64_t, 8> voxels{};
  for (int code = 1; code < 8; ++code) voxels[std::size_t(code)] = truth["timepoints"][0]["regions"][overlapRegionName(code)]["voxels"];
  for (int code = 1; code < 8; ++code)
    EXPECT_EQ(module.statistics().timePoints[0].regions[std::size_t(code)].voxels, voxels[std::size_t(code)]) << code;
  EXPECT_FALSE(ring.bands.empty());
  // The lens starts at the centre of mass of the union; the 2D views pass through it.
  const glm::ivec3 at = slicesThrough(module.context().geometry, module.state().lensCentre);
  EXPECT_EQ(module.slices(), at);
  // Render every view; deselecting every region empties the closeup's opaque hits.
  const RenderResult tcv = module.renderContextView(96, 96);
  const CloseupResult tic = module.renderCloseup(96, 96);
  int opaque = 0;
  for (float d : tic.image.depth) opaque += std::isfinite(d);
  EXPECT_GT(opaque, 50);
  for (int code = 1; code < 8; ++code) module.toggleRegion(code);
  const CloseupResult empty = module.renderCloseup(96, 96);
  for (float d : empty.image.depth) ASSERT_FALSE(std::isfinite(d));
  int tumorPixels = 0;
  for (const glm::vec4& c : tcv.color) tumorPixels += c.a == 1.f && c.r > 0.2f && c.g == 0.f && c.b == 0.f; // T1-only red
  EXPECT_GT(tumorPixels, 0);
  // Moving the lens moves the slices.
  module.setLens(module.state().lensCentre + glm::dvec3(10, 0, 0), 15);
  EXPECT_NE(module.slices().x, at.x);
  const RgbImage axial = module.renderSlice(SliceAxis::Axial).image;
  EXPECT_EQ(axial.width, int(module.context().geometry.size[0]));
  EXPECT_EQ(axial.height, int(module.context().geometry.size[1]));
  // Time point 2: the ring follows its statistics.
  module.setTimePoint(1);
  const TimePointOverlap& second = module.statistics().timePoints[1];
  double around = 0;
  for (int code : {1, 2, 3, 4, 5, 6}) around += double(second.regions[std::size_t(code)].voxels);
  const RingBand first = module.ring().bands.at(second.regions[7].voxels > 0 ? 1 : 0);
  EXPECT_NEAR(first.endRad - first.startRad, 2 * M_PI * double(second.regions[std::size_t(first.code)].voxels) / around, 1e-9);
  EXPECT_NE(second.regions[2].voxels, module.statistics().timePoints[0].regions[2].voxels); // the T2 region changed
  module.setTimePoint(0);
  // A cache folder with a complete set of transforms is used instead of registering.
  const std::string cache = folder / "cache";
  EXPECT_FALSE(hasStudyTransforms(readStudyManifest(study), cache));
  std::filesystem::copy(study + "/truth", cache);
  EXPECT_TRUE(hasStudyTransforms(readStudyManifest(study), cache));
  EXPECT_EQ(TumorComparison::readStudy(study, "", silentProgress(), cache).index.voxels, module.index().voxels);
  EXPECT_THROW(module.setLens(glm::dvec3(0.0), -1), InputError);
  EXPECT_THROW(module.loadStudy((folder / "nothing")), InputError);
  EXPECT_TRUE(module.loaded()); // the failed load kept the study
}

TEST(IlluminationLabModule, Reads_a_study_s_reference_T1_and_renders_every_model_under_one_camera) {
  test::TempFolder folder;
  const std::string study = (folder / "study");
  test::writeSampleStudy(study);
  IlluminationLab lab;
  lab.load(IlluminationLab::readVolume(study));
  EXPECT_EQ(lab.volume().geometry.size[2], 181u); // the Colin27 T1
  lab.settings(IlluminationModel::HalfAngle).halfAngle.slices = 64;
  const RenderResult a = lab.render(IlluminationModel::HalfAngle, 32, 32);
  const RenderResult b = lab.render(IlluminationModel::Phong, 32, 32);
  EXPECT_EQ(a.model, "half-angle");
  EXPECT_EQ(b.model, "phong");
  EXPECT_FALSE(lab.render(IlluminationModel::Phong, 32, 32).built.size()); // its own graph: nothing rebuilt
  EXPECT_THROW(IlluminationLab::readVolume(folder / "missing"), InputError);
}
