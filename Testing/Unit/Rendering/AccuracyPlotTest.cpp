// The accuracy plot reads on its own (issue 21): title, axis labels, tick values and legend
// are drawn text (BitmapFont covers printable ASCII), and the truth panels appear only with
// truth values.
#include "Bench/AccuracyPlot.h"
#include "Slicing/BitmapFont.h"

#include <gtest/gtest.h>

#include <set>

using namespace tv;

namespace {
std::size_t darkPixels(const RgbImage& image, int x0, int y0, int x1, int y1) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3] < 100;
  return n;
}
} // namespace

TEST(BitmapFont, Every_printable_ASCII_character_has_its_own_glyph) {
  std::set<std::vector<std::uint8_t>> seen;
  for (char c = 33; c < 127; ++c) {
    ASSERT_TRUE(hasGlyph(c)) << c;
    RgbImage image{6, 8, std::vector<std::uint8_t>(6 * 8 * 3, 255)};
    drawPlainText(image, 0, 0, std::string(1, c));
    EXPECT_TRUE(seen.insert(image.rgb).second) << "glyph of '" << c << "' repeats another";
  }
  EXPECT_TRUE(hasGlyph(' '));
}

TEST(AccuracyPlot, Has_a_title_labelled_axes_and_a_legend_and_truth_panels_only_with_truth) {
  std::vector<bench::AccuracyRow> rows;
  for (double v : {1.0, 2.0, 4.0}) {
    bench::AccuracyRow r;
    r.model = "phong", r.knob = "step_mm", r.value = v, r.timeMs = 10 * v, r.buildMs = 100, r.rmse = 1e-3 * v;
    rows.push_back(r);
  }
  const RgbImage plain = bench::accuracyPlot(rows, {"ch2", 96, 96, 0.5});
  for (auto& r : rows) r.truthRmse = 2 * r.rmse;
  const RgbImage truth = bench::accuracyPlot(rows, {"ch2", 96, 96, 0.5});
  EXPECT_GT(truth.height, plain.height); // a second row of panels
  EXPECT_GT(darkPixels(plain, 80, 10, 600, 24), 200u);                       // the title line
  EXPECT_GT(darkPixels(plain, 30, 50, 76, 350), 100u);                       // y tick values and label
  EXPECT_GT(darkPixels(plain, 80, 352, 500, 380), 100u);                     // x tick values and label
  EXPECT_GT(darkPixels(plain, plain.width - 330, 40, plain.width, 80), 50u); // the legend
}
