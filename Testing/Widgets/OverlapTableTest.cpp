// The overlap table under the offscreen Qt platform: toggling a region's row changes the one
// linked state, and the ring (dimmed segment) and the closeup (no pixel of that colour left)
// follow; the opacity slider reaches the ellipsoid diagram; the ellipsoid diagram renders
// offscreen (no display) with content and the lens ring.
#include "CubeScene.h"
#include "Fixtures/TestFixtures.h"

#include "TumorComparisonPanel.h"

#include <QCheckBox>
#include <QSlider>
#include <QTest>
#include <gtest/gtest.h>

#include <cmath>

using namespace tv;
using tv::test::loadCube;

namespace {

struct Shown {
  TumorComparisonPanel panel;
  Shown() {
    loadCube(panel.module());
    panel.model().studyLoaded();
    panel.resize(1200, 800);
    panel.show();
    QTest::qWait(50);
    panel.closeupView().cancelRender();
    panel.contextView().cancelRender();
    panel.ellipsoids().cancelRender();
  }
};

/// Closeup pixels of a mostly red surface (T1 only: red, T1+T2: yellow); the lens ring's
/// pure red (1, 0, 0) is not a surface.
int redPixels(const RenderResult& image) {
  int n = 0;
  for (const glm::vec4& c : image.color) n += c.r > 0.25f && c.g < 0.3f * c.r && c.b < 0.3f * c.r && c != glm::vec4(1, 0, 0, 1);
  return n;
}

} // namespace

TEST(OverlapTableWidget, Unchecking_a_region_deselects_it_and_the_ring_and_the_closeup_follow) {
  Shown s;
  OverlapTableWidget& table = s.panel.table();
  ASSERT_EQ(table.rowCount(), 7);
  ASSERT_NE(table.visibility(1), nullptr);
  EXPECT_TRUE(table.visibility(1)->isChecked());
  s.panel.closeupView().renderNow();
  ASSERT_GT(redPixels(s.panel.closeupView().lastResult()), 100) << "T1 is visible before";
  // The ring's T1 segment at its label point: full red before.
  const RingDiagram ring = s.panel.module().ring();
  const RingLabel* t1 = nullptr;
  for (const RingLabel& label : ring.labels) t1 = label.code == 1 ? &label : t1;
  ASSERT_NE(t1, nullptr);
  const QPoint at = s.panel.ring().toWidget(t1->x, t1->y).toPoint();
  EXPECT_EQ(s.panel.ring().grab().toImage().pixelColor(at).red(), 255);

  table.visibility(1)->click(); // as a user's click on the box
  EXPECT_FALSE(s.panel.model().state().selected[1]);
  EXPECT_TRUE(s.panel.model().state().selected[3]);
  // The ring draws the deselected segment dimmed (QColor::darker(300): a third).
  EXPECT_EQ(s.panel.ring().grab().toImage().pixelColor(at).red(), 85);
  // The closeup: T1 only is no longer drawn inside the lens; the yellow block still is.
  s.panel.closeupView().renderNow();
  const RenderResult& closeup = s.panel.closeupView().lastResult();
  int yellow = 0;
  for (const glm::vec4& c : closeup.color) yellow += c.r > 0.25f && std::abs(c.r - c.g) < 0.05f && c.b < 0.3f * c.r;
  EXPECT_GT(yellow, 100);
  // The lens (20 mm around the cube's centre) holds all of the cube: no red is left anywhere.
  EXPECT_EQ(redPixels(closeup), 0);
  // Toggling from the ring checks the box again: one state.
  QTest::mouseClick(&s.panel.ring(), Qt::LeftButton, Qt::NoModifier, at);
  EXPECT_TRUE(s.panel.model().state().selected[1]);
  EXPECT_TRUE(table.visibility(1)->isChecked());
}

TEST(OverlapTableWidget, The_opacity_slider_of_a_mask_changes_its_ellipsoids) {
  Shown s;
  EllipsoidDiagramView& view = s.panel.ellipsoids();
  view.renderNow();
  const RenderResult before = view.lastResult();
  s.panel.table().opacity(1)->setValue(10);
  EXPECT_NEAR(s.panel.model().state().opacity[1], 0.1, 1e-9);
  view.renderNow();
  const RenderResult& after = view.lastResult();
  ASSERT_EQ(after.color.size(), before.color.size());
  // The T1 ellipsoid is nearly clear now: its centre is much darker than before.
  const std::size_t centre = after.index(after.width / 2, after.height / 2);
  EXPECT_LT(after.color[centre].r, 0.5f * before.color[centre].r);
}

TEST(EllipsoidDiagramView, Offscreen_it_is_not_blank_and_shows_the_lens_ring) {
  Shown s;
  EllipsoidDiagramView& view = s.panel.ellipsoids();
  view.renderNow();
  const QImage image = view.grab().toImage();
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(view.ellipsoidCount(), 2u); // the cube's T1 and T2 components
  int lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) lit += qGray(image.pixel(x, y)) > 20;
  EXPECT_GT(lit, image.width() * image.height() / 20) << "not blank";
  // The lens ring where the closeup's camera projects the lens, in the view's pixels.
  const Camera camera = s.panel.module().closeupCamera();
  const glm::dvec3 ring = projectedSphere(camera, view.width(), view.height(), s.panel.model().state().lensCentre,
                                          s.panel.model().state().lensRadiusMm);
  ASSERT_GT(ring.z, 5);
  int red = 0, samples = 0;
  for (int a = 0; a < 24; ++a) {
    const double angle = 2 * 3.14159265358979 * a / 24;
    const int x = int(std::lround(ring.x + ring.z * std::cos(angle))), y = int(std::lround(ring.y + ring.z * std::sin(angle)));
    if (!image.rect().contains(x, y)) continue;
    ++samples;
    const QColor c = image.pixelColor(x, y);
    red += c.red() > 200 && c.green() < 60 && c.blue() < 60;
  }
  EXPECT_GE(samples, 6); // the view is narrower than tall: the ring's sides may leave it
  EXPECT_GE(red, samples - 2);
}

TEST(OverlapTableWidget, Mask_mode_has_three_rows_and_hiding_a_mask_recolours_the_closeup) {
  Shown s;
  s.panel.model().setOverlapMode(false);
  OverlapTableWidget& table = s.panel.table();
  ASSERT_EQ(table.rowCount(), 3);
  EXPECT_EQ(table.visibility(3), nullptr); // no region rows in mask mode
  table.visibility(2)->click();           // T2 hidden: the T1+T2 block is drawn as T1, red
  for (int code : {2, 3, 6, 7}) EXPECT_FALSE(s.panel.model().state().selected[std::size_t(code)]) << code;
  s.panel.closeupView().renderNow();
  int yellow = 0;
  for (const glm::vec4& c : s.panel.closeupView().lastResult().color) yellow += c.r > 0.25f && std::abs(c.r - c.g) < 0.05f && c.b < 0.3f * c.r;
  EXPECT_EQ(yellow, 0);
  EXPECT_GT(redPixels(s.panel.closeupView().lastResult()), 100);
}
