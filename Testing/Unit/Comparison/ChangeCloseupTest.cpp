// The change closeup (thesis 7.3.4) on synthetic balls with known growth and shrinkage:
// the signed change on the surface and in the rendered view, its colours, the arrow
// thinning, the lens, and time points with an empty mask.
#include "Fixtures/TestFixtures.h"

#include "Comparison/ChangeCloseup.h"
#include "Comparison/ChangeColourMap.h"
#include "Comparison/TumorComparison.h"
#include "Core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace tv;

namespace {

constexpr double kRadius = 10, kGrowth = 4;

/// A ball of radius 10 mm at time point `base` and, at the other time point, the same ball
/// joined by one shifted 4 mm along +i: grown by 4 mm on the +i side, unchanged on the
/// far side. 48^3 voxels of 1 mm, mask T1 (bits 0 and 3).
struct GrownBall {
  Geometry grid = test::makeGeometry(48, 48, 48, {1, 1, 1});
  glm::dvec3 centreIndex{22, 24, 24};
  ImageU8 index{grid, 0};
  explicit GrownBall(bool firstBefore = true, bool emptyAfter = false) {
    const std::uint8_t ball = firstBefore ? 1 : 8, grown = firstBefore ? 8 : 1;
    for (std::size_t k = 0; k < 48; ++k)
      for (std::size_t j = 0; j < 48; ++j)
        for (std::size_t i = 0; i < 48; ++i) {
          const glm::dvec3 p(i, j, k);
          const bool inBall = glm::length(p - centreIndex) <= kRadius;
          const bool inShifted = glm::length(p - centreIndex - glm::dvec3(kGrowth, 0, 0)) <= kRadius;
          if (inBall) index.at(i, j, k) |= ball;
          if (!emptyAfter && (inBall || inShifted)) index.at(i, j, k) |= grown;
        }
  }
  glm::dvec3 centre() const { return grid.indexToWorld(centreIndex); }
  glm::dvec3 axis() const { return glm::normalize(grid.indexToWorld(glm::dvec3(1, 0, 0)) - grid.indexToWorld(glm::dvec3(0.0))); }
  /// The closeup camera 80 mm from the centre along `side` (unit, world), looking at it.
  ChangeCloseupRequest request(const std::shared_ptr<const ChangeSurface>& surface, const glm::dvec3& side) const {
    ChangeCloseupRequest r;
    r.surface = surface;
    r.camera.target = centre();
    r.camera.eye = centre() + 80.0 * side;
    r.camera.up = glm::abs(side.z) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    r.width = r.height = 96;
    r.lensCentre = centre();
    r.lensRadiusMm = 60; // around everything
    return r;
  }
};

/// The vertex farthest along `direction` from `centre`.
std::size_t extremeVertex(const ChangeSurface& s, const glm::dvec3& centre, const glm::dvec3& direction) {
  std::size_t best = 0;
  for (std::size_t v = 0; v < s.positions.size(); ++v)
    if (glm::dot(s.positions[v] - centre, direction) > glm::dot(s.positions[best] - centre, direction)) best = v;
  return best;
}

} // namespace

TEST(ChangeCloseup, A_ball_grown_by_4_mm_on_one_side_shows_plus_4_mm_there_within_a_voxel_and_0_on_the_far_side) {
  const GrownBall ball;
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  ASSERT_FALSE(surface->empty());
  EXPECT_TRUE(surface->message.empty()) << surface->message;
  // On the mesh: the grown pole and the far pole.
  const std::size_t grownPole = extremeVertex(*surface, ball.centre(), ball.axis());
  const std::size_t farPole = extremeVertex(*surface, ball.centre(), -ball.axis());
  EXPECT_NEAR(surface->signedMm[grownPole], kGrowth, 1.0);
  EXPECT_NEAR(surface->signedMm[farPole], 0.0, 0.5);
  EXPECT_GT(glm::dot(glm::dvec3(surface->motion[grownPole]), ball.axis()), 0.7) << "the surface moved outward along +i";

  // In the view: the centre pixel seen from the grown side, then from the far side.
  const ChangeCloseupResult grown = renderChangeCloseup(ball.request(surface, ball.axis()));
  const auto atGrown = grown.at(48, 48);
  ASSERT_TRUE(atGrown);
  EXPECT_NEAR(atGrown->signedMm, kGrowth, 1.0);
  EXPECT_NEAR(glm::dot(atGrown->world - ball.centre(), ball.axis()), kRadius + kGrowth, 1.5) << "the hit is the grown pole";
  const glm::ivec3 expectedVoxel(glm::round(ball.grid.worldToIndex(atGrown->world)));
  EXPECT_EQ(atGrown->voxel, expectedVoxel);
  const glm::vec4 warm = grown.image.color[grown.image.index(48, 48)];
  EXPECT_GT(warm.r, 1.5f * warm.b) << "growth is in the warm arm";

  const ChangeCloseupResult far = renderChangeCloseup(ball.request(surface, -ball.axis()));
  const auto atFar = far.at(48, 48);
  ASSERT_TRUE(atFar);
  EXPECT_NEAR(atFar->signedMm, 0.0, 0.5);
  const glm::vec4 neutral = far.image.color[far.image.index(48, 48)];
  EXPECT_NEAR(neutral.r, neutral.b, 0.05f * std::max(neutral.r, 0.1f) + 0.02f) << "no change is the neutral grey";
}

TEST(ChangeCloseup, A_shrink_gives_negative_values_in_the_cool_arm_moving_inward) {
  const GrownBall ball(false); // the large shape first: it shrinks by 4 mm on the +i side
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  const std::size_t pole = extremeVertex(*surface, ball.centre(), ball.axis());
  EXPECT_NEAR(surface->signedMm[pole], -kGrowth, 1.0);
  EXPECT_LT(glm::dot(glm::dvec3(surface->motion[pole]), ball.axis()), -0.7) << "the surface moved inward";
  const ChangeCloseupResult view = renderChangeCloseup(ball.request(surface, ball.axis()));
  const auto at = view.at(48, 48);
  ASSERT_TRUE(at);
  EXPECT_NEAR(at->signedMm, -kGrowth, 1.0);
  const glm::vec4 cool = view.image.color[view.image.index(48, 48)];
  EXPECT_GT(cool.b, 1.5f * cool.r) << "shrinkage is in the cool arm";
  // The same masks read the other way round (time point 2 to 1) are growth again.
  const ChangeSurface reversed = buildChangeSurface(ball.index, 1, 1, 0);
  EXPECT_NEAR(reversed.signedMm[extremeVertex(reversed, ball.centre(), ball.axis())], kGrowth, 1.0);
}

TEST(ChangeCloseup, Arrow_thinning_keeps_the_largest_changes_and_spaces_the_rest) {
  // Vectors every 1 mm along a line, lengths with a known maximum at x = 17.
  std::vector<ChangeVector> vectors;
  for (int x = 0; x < 40; ++x) {
    ChangeVector v;
    v.position = glm::dvec3(x, 0, 0);
    v.direction = glm::dvec3(1, 0, 0);
    v.lengthMm = x == 17 ? 9.0 : 1.0 + (x * 7 % 5);
    vectors.push_back(v);
  }
  const double spacing = 4;
  const std::vector<std::size_t> kept = thinArrows(vectors, spacing, 100);
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front(), 17u) << "the largest change comes first";
  for (std::size_t a = 0; a < kept.size(); ++a)
    for (std::size_t b = a + 1; b < kept.size(); ++b)
      EXPECT_GE(glm::length(vectors[kept[a]].position - vectors[kept[b]].position), spacing);
  // Each dropped vector has a kept one at least as long within the spacing.
  for (std::size_t n = 0; n < vectors.size(); ++n) {
    if (std::find(kept.begin(), kept.end(), n) != kept.end()) continue;
    bool covered = false;
    for (std::size_t k : kept)
      covered |= glm::length(vectors[k].position - vectors[n].position) < spacing && vectors[k].lengthMm >= vectors[n].lengthMm;
    EXPECT_TRUE(covered) << "vector " << n;
  }
  EXPECT_LE(kept.size(), std::size_t(40 / spacing + 1));
  const std::vector<std::size_t> two = thinArrows(vectors, spacing, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], 17u);
  EXPECT_DOUBLE_EQ(vectors[two[1]].lengthMm, 5.0) << "the cap keeps the longest";
}

TEST(ChangeCloseup, Arrows_are_drawn_on_the_grown_side_and_change_pixels_there) {
  const GrownBall ball;
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  // Seen from the side (+j): the growth along +i lies across the image.
  ChangeCloseupRequest r = ball.request(surface, glm::dvec3(0, 1, 0));
  const ChangeCloseupResult plain = renderChangeCloseup(r);
  r.arrows = true;
  r.arrowSpacingMm = 3;
  const ChangeCloseupResult arrows = renderChangeCloseup(r);
  EXPECT_GT(arrows.arrowsDrawn, 0u);
  std::size_t changed = 0;
  for (std::size_t n = 0; n < plain.image.color.size(); ++n) changed += plain.image.color[n] != arrows.image.color[n];
  EXPECT_GT(changed, 0u);
}

TEST(ChangeCloseup, The_height_map_moves_the_grown_pole_outward_by_the_exaggerated_change) {
  const GrownBall ball;
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  ChangeCloseupRequest r = ball.request(surface, ball.axis());
  const ChangeCloseupResult flat = renderChangeCloseup(r);
  r.heightMap = true;
  r.exaggeration = 2;
  const ChangeCloseupResult raised = renderChangeCloseup(r);
  const std::size_t n = flat.image.index(48, 48);
  // +4 mm times 2, toward the eye, within a voxel.
  EXPECT_NEAR(double(flat.image.depth[n]) - double(raised.image.depth[n]), 2 * kGrowth, 1.0);
  // The readout stays the measured surface point and change.
  ASSERT_TRUE(raised.at(48, 48));
  EXPECT_NEAR(raised.at(48, 48)->signedMm, kGrowth, 1.0);
}

TEST(ChangeCloseup, The_lens_cuts_the_surface_away_outside_its_sphere) {
  const GrownBall ball;
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  ChangeCloseupRequest r = ball.request(surface, ball.axis());
  r.lensRadiusMm = 5; // inside the ball: no surface within it
  const ChangeCloseupResult inside = renderChangeCloseup(r);
  for (float d : inside.image.depth) ASSERT_FALSE(std::isfinite(d));
  r.lensLimits = false;
  EXPECT_TRUE(renderChangeCloseup(r).at(48, 48));
}

TEST(ChangeCloseup, Renders_of_one_request_are_identical) {
  const GrownBall ball;
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  ChangeCloseupRequest r = ball.request(surface, glm::normalize(glm::dvec3(1, 1, 0.5)));
  r.arrows = r.skeleton = true;
  const ChangeCloseupResult a = renderChangeCloseup(r), b = renderChangeCloseup(r);
  EXPECT_EQ(a.image.color, b.image.color);
  EXPECT_EQ(a.image.depth, b.image.depth);
}

TEST(ChangeCloseup, An_empty_mask_at_one_time_point_gives_an_unmeasured_surface_and_a_message) {
  const GrownBall ball(true, true); // nothing at time point 2
  const auto surface = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 1, 0, 1));
  EXPECT_FALSE(surface->message.empty());
  ASSERT_FALSE(surface->empty()) << "the first time point's surface is still shown";
  for (float mm : surface->signedMm) EXPECT_TRUE(std::isnan(mm));
  ChangeCloseupRequest r = ball.request(surface, ball.axis());
  r.arrows = true;
  const ChangeCloseupResult view = renderChangeCloseup(r);
  const auto at = view.at(48, 48);
  ASSERT_TRUE(at);
  EXPECT_TRUE(std::isnan(at->signedMm));
  EXPECT_EQ(view.arrowsDrawn, 0u);
  // Both empty (the PET mask here): an empty surface and an empty image.
  const auto none = std::make_shared<const ChangeSurface>(buildChangeSurface(ball.index, 4, 0, 1));
  EXPECT_TRUE(none->empty());
  EXPECT_FALSE(none->message.empty());
  const ChangeCloseupResult blank = renderChangeCloseup(ball.request(none, ball.axis()));
  EXPECT_FALSE(blank.at(48, 48));
}

TEST(ChangeCloseup, The_colour_map_diverges_from_a_neutral_grey_and_the_range_covers_the_maximum) {
  const glm::vec3 zero = divergingColour(0), growth = divergingColour(1), shrink = divergingColour(-1);
  EXPECT_FLOAT_EQ(zero.r, zero.b);
  EXPECT_FLOAT_EQ(zero.r, zero.g);
  EXPECT_GT(growth.r, growth.b);
  EXPECT_GT(shrink.b, shrink.r);
  EXPECT_TRUE(std::isfinite(divergingColour(std::numeric_limits<double>::quiet_NaN()).r));
  EXPECT_DOUBLE_EQ(niceChangeRange(3.2), 5.0);
  EXPECT_DOUBLE_EQ(niceChangeRange(4.0), 5.0);
  EXPECT_DOUBLE_EQ(niceChangeRange(11), 20.0);
  EXPECT_DOUBLE_EQ(niceChangeRange(0), 1.0);
}

TEST(ChangeCloseup, The_module_selects_the_mask_that_changed_most_and_renders_its_change) {
  GrownBall ball;
  // Add a T2 mask that changes less (one voxel more at time point 2).
  ball.index.at(5, 5, 5) |= 2 | 16;
  ball.index.at(6, 5, 5) |= 16;
  TumorComparison module;
  EXPECT_THROW(module.changeSurface(), InputError) << "no study yet";
  EXPECT_THROW(module.renderChange(16, 16), InputError);
  module.load(test::makeVolume(ball.grid, [](std::size_t, std::size_t, std::size_t) { return 1.f; }), ball.index);
  EXPECT_EQ(module.state().changeMask, 1);
  EXPECT_EQ(largestChangeMask(module.index()), 1);
  // Linked like the closeup: its camera, its lens, the state's options.
  module.setLens(ball.centre() + glm::dvec3(1, 2, 3), 17);
  module.setOrbit(70, module.state().elevationDeg);
  module.setChangeOptions(true, false, module.state().changeExaggeration, false);
  const TumorComparison::ChangeJob job = module.changeJob(64, 48);
  EXPECT_EQ(job.request.camera.eye, module.closeupCamera().eye);
  EXPECT_EQ(job.request.camera.target, module.closeupCamera().target);
  EXPECT_EQ(job.request.lensCentre, ball.centre() + glm::dvec3(1, 2, 3));
  EXPECT_EQ(job.request.lensRadiusMm, 17);
  EXPECT_TRUE(job.request.arrows);
  EXPECT_EQ(job.mask, 1);
  const ChangeCloseupResult view = module.renderChange(64, 48);
  EXPECT_EQ(view.image.width, 64);
  EXPECT_EQ(view.image.height, 48);
  EXPECT_NEAR(module.changeSurface()->change.maxMm, kGrowth, 1.0);
  EXPECT_THROW(buildChangeSurface(ball.index, 3, 0, 1), InputError);
  EXPECT_THROW(buildChangeSurface(ball.index, 1, 1, 1), InputError);
}
