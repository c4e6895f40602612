// The overlap visibility table's state (Logic, no Qt): its rows against the sizes the scene
// was built with, the closeup it drives checked pixel by pixel inside the lens, mask mode's
// three colours, per-region opacity; the ring's labels and stippled separators.
#include "Fixtures/TestFixtures.h"

#include "Comparison/TumorComparison.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

/// 40^3 voxels of 1 mm: a T2 block (code 2) of 20^3 with a T1+T2 core (code 3) of 8^3 in
/// its middle; so T2 only = 8000 - 512 voxels, T1+T2 = 512, every other region empty.
TumorComparison blockScene() {
  const Geometry g = test::makeGeometry(40, 40, 40);
  ImageF context = test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 10.f; });
  ImageU8 index(g, 0);
  for (std::size_t k = 10; k < 30; ++k)
    for (std::size_t j = 10; j < 30; ++j)
      for (std::size_t i = 10; i < 30; ++i) index.at(i, j, k) = (i >= 16 && i < 24 && j >= 16 && j < 24 && k >= 16 && k < 24) ? 3 : 2;
  TumorComparison module;
  module.load(std::move(context), std::move(index));
  // A lens holding all of the tumor (half-diagonal of the block: 17.3 mm), so no tumor lies
  // outside it and every pixel of the lens shows only what the table lets through.
  module.setLens(glm::dvec3(19.5, 19.5, 19.5), 19);
  return module;
}

/// Pixels inside the lens's silhouette (shrunk by 2 px against the ring's antialiasing).
template <typename Check>
void forEachLensPixel(const TumorComparison& module, const RenderResult& image, const Check& check) {
  const glm::dvec3 ring = projectedSphere(module.closeupCamera(), image.width, image.height, module.state().lensCentre,
                                          module.state().lensRadiusMm);
  ASSERT_GT(ring.z, 10);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (std::hypot(x - ring.x, y - ring.y) < ring.z - 2) check(image.color[image.index(x, y)]);
}

} // namespace

TEST(OverlapTable, Has_seven_region_rows_with_the_scene_sizes_and_three_mask_rows_in_mask_mode) {
  TumorComparison module = blockScene();
  const auto rows = module.overlapTable();
  ASSERT_EQ(rows.size(), 7u);
  for (const OverlapTableRow& row : rows) {
    const std::int64_t expected = row.code == 2 ? 8000 - 512 : row.code == 3 ? 512 : 0;
    EXPECT_EQ(row.size.voxels, expected) << row.name;
    EXPECT_NEAR(row.size.ml, double(expected) / 1000.0, 1e-9) << row.name; // 1 mm^3 voxels
    EXPECT_TRUE(row.visible);
    EXPECT_EQ(row.colour, overlapColour(row.code));
  }
  EXPECT_EQ(rows[1].name, "T1+T2");
  EXPECT_EQ(rows[1].colourName, "yellow");
  module.setOverlapMode(false);
  const auto masks = module.overlapTable();
  ASSERT_EQ(masks.size(), 3u);
  EXPECT_EQ(masks[0].size.voxels, 512);  // T1
  EXPECT_EQ(masks[1].size.voxels, 8000); // T2
  EXPECT_EQ(masks[2].size.voxels, 0);    // PET
  // Hiding a mask hides every region of it (what the ring's mask mode does).
  module.setRowVisible(2, false);
  for (int code : {2, 3, 6, 7}) EXPECT_FALSE(module.state().selected[std::size_t(code)]) << code;
  for (int code : {1, 4, 5}) EXPECT_TRUE(module.state().selected[std::size_t(code)]) << code;
  EXPECT_NE(test::inputErrorOf([&] { module.setRowVisible(3, true); }), ""); // no such row in mask mode
  EXPECT_NE(test::inputErrorOf([&] { module.setOpacity(3, 1.5); }), "");
}

TEST(OverlapTable, With_one_region_visible_the_closeup_has_pixels_only_of_its_colour_inside_the_lens) {
  TumorComparison module = blockScene();
  for (int code = 1; code < 8; ++code) module.setRowVisible(code, code == 3); // only T1+T2
  const RenderResult image = module.renderCloseup(160, 160).image;
  // Contours and SSAO only darken or mix in grey, so every pixel is yellow * k + grey: red
  // equals green and blue is their minimum. The T2 shell around the core, hidden, would add
  // green (the haze of issue 15) if it were drawn inside the lens.
  int yellow = 0, checked = 0;
  forEachLensPixel(module, image, [&](const glm::vec4& c) {
    ++checked;
    EXPECT_NEAR(c.r, c.g, 1e-4f);
    EXPECT_LE(c.b, c.r + 1e-4f);
    yellow += c.r - c.b > 0.2f;
  });
  EXPECT_GT(checked, 1000);
  EXPECT_GT(yellow, 200); // the core is drawn (the check above is not vacuous)
  // Only T2 visible: green only (red equals blue), and the core is no longer yellow.
  for (int code = 1; code < 8; ++code) module.setRowVisible(code, code == 2);
  int green = 0;
  forEachLensPixel(module, module.renderCloseup(160, 160).image, [&](const glm::vec4& c) {
    EXPECT_NEAR(c.r, c.b, 1e-4f);
    green += c.g - c.r > 0.2f;
  });
  EXPECT_GT(green, 200);
}

TEST(OverlapTable, In_mask_mode_the_closeup_draws_the_shown_masks_in_their_own_colours) {
  TumorComparison module = blockScene();
  module.setOverlapMode(false);
  module.setRowVisible(2, false); // T2 hidden: the core is T1, drawn red, not yellow
  const RenderResult image = module.renderCloseup(160, 160).image;
  int red = 0;
  forEachLensPixel(module, image, [&](const glm::vec4& c) {
    EXPECT_NEAR(c.g, c.b, 1e-4f);
    red += c.r - c.g > 0.2f;
  });
  EXPECT_GT(red, 200);
}

TEST(OverlapTable, A_regions_opacity_lets_the_region_behind_it_show_through_by_that_amount) {
  TumorComparison module = blockScene();
  module.setOrbit(0, 0); // looking along +y at the block's face
  module.setOpacity(2, 0.3);
  CloseupRequest r = module.closeupRequest(1, 1); // one pixel: the centre ray, no contours
  r.ssao = false;
  const glm::vec4 c = renderCloseup(r).image.color[0];
  // The centre ray meets T2's face (green, opacity 0.3, lit head-on: shade 1), then the core
  // (yellow, opaque; inside the tumor its normal is undefined, so it is shaded 1):
  // 0.3 green + 0.7 yellow = (0.7, 1.0, 0).
  EXPECT_NEAR(c.r, 0.7f, 0.02f);
  EXPECT_NEAR(c.g, 1.0f, 0.02f);
  EXPECT_NEAR(c.b, 0.0f, 1e-4f);
  EXPECT_NEAR(c.a, 1.0f, 1e-4f);
}

TEST(RingDiagram, Every_non_empty_segment_has_a_label_on_it_naming_the_region_and_its_share) {
  // Sizes: T1 500, T2 300, T1+T2 120, PET 0 (empty), T1+PET 60, T2+PET 90, all three 40.
  TimePointOverlap s;
  const std::array<std::int64_t, 8> regions{0, 500, 300, 120, 0, 60, 90, 40};
  for (int c = 1; c < 8; ++c) s.regions[std::size_t(c)].voxels = regions[std::size_t(c)];
  for (int c = 1; c < 8; ++c)
    for (int m = 0; m < 3; ++m)
      if (c & (1 << m)) s.masks[std::size_t(m)].voxels += regions[std::size_t(c)];
  const RingDiagram ring = RingDiagram::overlaps(s, 1.0);
  ASSERT_EQ(ring.labels.size(), 6u); // 7 regions, PET only empty
  const double total = 1110;
  for (const RingLabel& label : ring.labels) {
    ASSERT_NE(regions[std::size_t(label.code)], 0) << label.text;
    EXPECT_EQ(ring.codeAt(label.x, label.y).value_or(0), label.code) << label.text; // on its own segment
    const long percent = std::lround(100.0 * double(regions[std::size_t(label.code)]) / total);
    EXPECT_EQ(label.text, std::string(overlapRegionName(label.code)) + " " + std::to_string(percent) + "%");
    if (label.code != 7) {
      EXPECT_GT(std::hypot(label.textX, label.textY), 1.0) << "text outside the ring";
    }
  }
  const RingDiagram masks = RingDiagram::masks(s, 1.0);
  ASSERT_EQ(masks.labels.size(), 3u);
  EXPECT_EQ(masks.labels[0].text, "T1 " + std::to_string(std::lround(100.0 * 720 / (720 + 550 + 190))) + "%");
}

TEST(RingDiagram, Stippled_separators_mark_borders_where_one_masks_colour_continues) {
  TimePointOverlap s;
  for (int c = 1; c < 8; ++c) s.regions[std::size_t(c)].voxels = 100;
  for (int m = 0; m < 3; ++m) s.masks[std::size_t(m)].voxels = 400;
  const RingDiagram ring = RingDiagram::overlaps(s, 1.0);
  // Sector order T1, T1+T2, T2, T2+PET, PET, T1+PET, each 60 degrees; a pair's lower mask is
  // its inner band, so the same colour continues in the inner band across T1|T1+T2 (T1, at
  // 60 degrees), T2|T2+PET (T2, at 180) and T1+PET|T1 (T1, at 0), and nowhere else.
  ASSERT_EQ(ring.separators.size(), 3u);
  const double degrees = 180.0 / 3.14159265358979323846;
  EXPECT_EQ(ring.separators[0].mask, 1);
  EXPECT_NEAR(ring.separators[0].angleRad * degrees, 60, 1e-9);
  EXPECT_EQ(ring.separators[1].mask, 2);
  EXPECT_NEAR(ring.separators[1].angleRad * degrees, 180, 1e-9);
  EXPECT_EQ(ring.separators[2].mask, 1);
  EXPECT_NEAR(ring.separators[2].angleRad * degrees, 0, 1e-9);
  for (const RingSeparator& sep : ring.separators) {
    EXPECT_GT(sep.outerRadius, sep.innerRadius);
    EXPECT_GT(sep.innerRadius, 0); // the disc is not cut
  }
  EXPECT_TRUE(RingDiagram::masks(s, 1.0).separators.empty()); // three masks: three colours
}
