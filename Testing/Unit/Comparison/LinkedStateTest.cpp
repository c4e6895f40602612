// The rules of TumorComparison's linked state (Logic/Comparison/LinkedState): the ranges,
// the GUI's clamps against the scripts' refusals, the ring's and the table's selection masks,
// and which views an edit makes render again.
#include "Fixtures/TestFixtures.h"

#include "Comparison/TumorComparison.h"
#include "Core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

using namespace tv;

namespace {

/// A 16^3 study: a T1 block with a T1+T2 core at time point 1, and a PET block at time point 2.
TumorComparison smallStudy() {
  const Geometry g = test::makeGeometry(16, 16, 16, {1, 1, 1});
  ImageU8 index(g, 0);
  for (std::size_t k = 4; k < 12; ++k)
    for (std::size_t j = 4; j < 12; ++j)
      for (std::size_t i = 4; i < 12; ++i) index.at(i, j, k) = std::uint8_t((i >= 6 && i < 10 ? 3 : 1) | (4 << 3));
  TumorComparison module;
  module.load(test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 10.f; }), std::move(index));
  return module;
}

} // namespace

TEST(LinkedState, The_lens_radius_is_held_to_1_to_1000_mm_refused_by_scripts_and_clamped_by_drags) {
  LinkedState s;
  const glm::dvec3 c(1, 2, 3);
  EXPECT_EQ(s.setLens(c, 1.0), StatePart::Lens); // the ends are inside
  EXPECT_EQ(s.setLens(c, 1000.0), StatePart::Lens);
  for (double bad : {0.5, 0.0, -1.0, 1000.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(s.setLens(c + 1.0, bad), InputError) << bad;
    EXPECT_EQ(s.state().lensRadiusMm, 1000.0) << "a refused edit changes nothing";
    EXPECT_EQ(s.state().lensCentre, c);
  }
  // The GUI's drag stops at the ends; NaN and a non-finite centre are refused even there.
  s.setLens(c, 0.2, OutOfRange::Clamp);
  EXPECT_EQ(s.state().lensRadiusMm, 1.0);
  s.setLens(c, 5000, OutOfRange::Clamp);
  EXPECT_EQ(s.state().lensRadiusMm, 1000.0);
  EXPECT_THROW(s.setLens(c, std::nan(""), OutOfRange::Clamp), InputError);
  EXPECT_THROW(s.setLens(glm::dvec3(std::nan(""), 0, 0), 5, OutOfRange::Clamp), InputError);
  // The check the CLI runs before loading a study: the same range, its option named.
  EXPECT_NO_THROW(LinkedState::checkLensRadius(20));
  try {
    LinkedState::checkLensRadius(0.5, "--lens radius");
    ADD_FAILURE() << "0.5 mm accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--lens radius: must be within 1..1000 mm, not 0.5");
  }
}

TEST(LinkedState, The_time_point_is_0_or_1_and_setting_it_again_changes_nothing) {
  LinkedState s;
  for (int bad : {-1, 2, 7}) EXPECT_THROW(s.setTimePoint(bad), InputError) << bad;
  EXPECT_EQ(s.state().timePoint, 0);
  EXPECT_EQ(s.setTimePoint(1), StatePart::TimePoint);
  EXPECT_EQ(s.state().timePoint, 1);
  EXPECT_EQ(s.setTimePoint(1), 0u) << "no change, no re-render";
}

TEST(LinkedState, Orbit_elevation_and_opacities_are_refused_or_clamped_into_their_ranges) {
  LinkedState s;
  EXPECT_THROW(s.setOrbit(0, 90), InputError); // the pole: the camera's up vector degenerates
  EXPECT_THROW(s.setOrbit(std::nan(""), 0), InputError);
  s.setOrbit(400, -120, OutOfRange::Clamp);
  EXPECT_EQ(s.state().azimuthDeg, 400); // any finite azimuth
  EXPECT_EQ(s.state().elevationDeg, -89);
  EXPECT_THROW(s.setOpacity(1, 1.5), InputError);
  EXPECT_THROW(s.setOpacity(8, 0.5), InputError); // no such region
  s.setOpacity(1, 1.5, OutOfRange::Clamp);
  EXPECT_EQ(s.state().opacity[1], 1.0);
  s.setMaskOpacity(-0.5, OutOfRange::Clamp);
  EXPECT_EQ(s.state().maskOpacity, 0.0);
  EXPECT_THROW(s.setChange(3, 0, 1), InputError); // one mask, not an overlap
  EXPECT_THROW(s.setChange(2, 1, 1), InputError); // two different time points
  EXPECT_EQ(s.setChange(4, 1, 0), StatePart::ChangeSelection);
}

TEST(LinkedState, In_mask_mode_a_ring_segment_switches_every_region_of_its_mask) {
  LinkedState s; // every region selected
  ASSERT_TRUE(s.state().selected[7]);
  // Overlap mode: one region.
  EXPECT_EQ(s.toggleSegment(3), StatePart::Selection);
  for (int code = 1; code < 8; ++code) EXPECT_EQ(s.state().selected[std::size_t(code)], code != 3) << code;
  s.toggleSegment(3);
  // Mask mode: the T2 segment (code 2) switches every region holding T2 (bit 2): 2, 3, 6, 7.
  s.setOverlapMode(false);
  s.toggleSegment(2);
  for (int code = 1; code < 8; ++code) EXPECT_EQ(s.state().selected[std::size_t(code)], (code & 2) == 0) << code;
  EXPECT_EQ(s.state().shownMasks(), 1 | 4);
  // The mask's own region decides: with T2 alone reselected, a click switches all of T2 off.
  s.toggleRegion(2);
  s.toggleSegment(2);
  for (int code : {2, 3, 6, 7}) EXPECT_FALSE(s.state().selected[std::size_t(code)]) << code;
  EXPECT_THROW(s.toggleSegment(3), InputError); // mask mode has the masks 1, 2 and 4
  EXPECT_THROW(s.setRowVisible(5, true), InputError);
  // The PET row's check box (mask mode) switches 4, 5, 6, 7 and nothing else.
  s.setRowVisible(4, false);
  for (int code = 1; code < 8; ++code) EXPECT_EQ(s.state().selected[std::size_t(code)], code == 1) << code;
}

TEST(LinkedState, Moving_the_lens_re_renders_the_context_view_only_while_it_is_clipped_in_front_of_the_lens) {
  TumorComparison module = smallStudy();
  const StateParts moved = module.setLens(module.state().lensCentre + glm::dvec3(1, 0, 0), 5);
  ASSERT_EQ(moved, StatePart::Lens);
  auto rerenders = [&](ComparisonView view) { return (moved & module.dependencies(view)) != 0; };
  EXPECT_FALSE(rerenders(ComparisonView::Context)) << "the context view's request holds no lens";
  EXPECT_TRUE(rerenders(ComparisonView::Closeup));
  EXPECT_TRUE(rerenders(ComparisonView::Ellipsoids));
  EXPECT_TRUE(rerenders(ComparisonView::Slices));
  // Clipped in front of the lens, the clip plane goes through the lens centre: now it does.
  EXPECT_EQ(module.setContextClip(ContextClipMode::InFrontOfLens), StatePart::ContextDisplay);
  EXPECT_TRUE(rerenders(ComparisonView::Context));
  EXPECT_EQ(module.contextViewRequest(8, 8).clip.planePoint, module.state().lensCentre);
}

TEST(LinkedState, The_closeup_follows_the_cursor_only_while_it_shows_the_axial_plane) {
  TumorComparison module = smallStudy();
  const StateParts moved = module.setCursor(glm::dvec3(5, 6, 7));
  ASSERT_EQ(moved, StatePart::Cursor);
  EXPECT_EQ(moved & module.dependencies(ComparisonView::Closeup), 0u);
  EXPECT_NE(moved & module.dependencies(ComparisonView::Slices), 0u);
  module.setShowAxialPlane(true);
  EXPECT_NE(moved & module.dependencies(ComparisonView::Closeup), 0u);
  // The plane is the cursor's axial slice: the request changes with the cursor.
  const std::optional<double> plane = module.closeupRequest(8, 8).axialPlaneMm;
  ASSERT_TRUE(plane.has_value());
  module.setCursor(glm::dvec3(5, 6, 10));
  EXPECT_NE(module.closeupRequest(8, 8).axialPlaneMm.value_or(*plane), *plane);
}

TEST(LinkedState, The_brain_restriction_and_the_clip_follow_the_study) {
  TumorComparison module = smallStudy();
  EXPECT_EQ(module.setContextInBrain(true), 0u) << "no brain mask: it stays off";
  EXPECT_FALSE(module.state().contextInBrain);
  EXPECT_THROW(module.setContextClip(ContextClipMode(9)), InputError); // a damaged setting
  module.setContextClip(ContextClipMode::SuperiorHalf);
  EXPECT_EQ(module.state().clip.boxHi.z, 0.5); // identity directions: superior is +k
  // A time point's change re-renders what shows masks, not the change closeup (two fixed time points).
  const StateParts tp = module.setTimePoint(1);
  EXPECT_NE(tp & module.dependencies(ComparisonView::Ring), 0u);
  EXPECT_NE(tp & module.dependencies(ComparisonView::Context), 0u);
  EXPECT_EQ(tp & module.dependencies(ComparisonView::Change), 0u);
}
