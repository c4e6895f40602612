// The change closeup in the TumorComparison panel under the offscreen Qt platform: hovering
// the surface reads its change in mm, and the panel's selection of the time-point pair
// turns growth into shrinkage and says which time point is which.
#include "Fixtures/TestFixtures.h"

#include "Rendering/Camera.h"
#include "TumorComparisonPanel.h"

#include <QTest>
#include <gtest/gtest.h>

using namespace tv;

namespace {

/// T1 as a ball of radius 10 mm at time point 1 and the ball joined by one shifted 4 mm
/// along +i at time point 2: the +i pole grows by 4 mm. 48^3 voxels of 1 mm.
void loadGrownBall(TumorComparison& module, glm::dvec3& centre) {
  const Geometry g = test::makeGeometry(48, 48, 48, {1, 1, 1});
  const glm::dvec3 c(22, 24, 24);
  ImageU8 index(g, 0);
  for (std::size_t k = 0; k < 48; ++k)
    for (std::size_t j = 0; j < 48; ++j)
      for (std::size_t i = 0; i < 48; ++i) {
        const glm::dvec3 p(i, j, k);
        if (glm::length(p - c) <= 10) index.at(i, j, k) |= 1 | 8;
        if (glm::length(p - c - glm::dvec3(4, 0, 0)) <= 10) index.at(i, j, k) |= 8;
      }
  module.load(test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 10.f; }), std::move(index));
  centre = g.indexToWorld(c);
}

/// The signed mm at the start of the readout ("+3.9 mm growth, ...").
double readoutMm(const QString& text) { return text.section(' ', 0, 0).toDouble(); }

} // namespace

TEST(ChangeView, Hovering_the_grown_pole_shows_its_change_in_mm_and_the_reversed_pair_shows_shrinkage) {
  TumorComparisonPanel panel;
  glm::dvec3 centre;
  loadGrownBall(panel.module(), centre);
  panel.model().studyLoaded();
  panel.resize(1400, 800);
  panel.show();
  QTest::qWait(50);
  ChangeView& view = panel.changeView();
  view.cancelRender();
  EXPECT_EQ(panel.module().state().changeMask, 1);
  EXPECT_TRUE(view.caption().contains("time point 1 (before)")) << view.caption().toStdString();
  // The closeup's camera, turned to look at the +i pole (the orbit's azimuth whose eye lies
  // on the +i side), with the lens around the whole ball.
  panel.model().setLens(centre, 30);
  const glm::dvec3 axis = glm::normalize(panel.module().index().geometry.indexToWorld(glm::dvec3(1, 0, 0)) -
                                         panel.module().index().geometry.indexToWorld(glm::dvec3(0.0)));
  double azimuth = 0, best = -2;
  for (double a = -180; a < 180; a += 90) {
    const Camera c = Camera::orbit(centre, 100, a, 0);
    if (const double d = glm::dot(glm::normalize(c.eye - centre), axis); d > best) best = d, azimuth = a;
  }
  panel.model().setOrbit(azimuth, 0);
  view.cancelRender();
  view.renderNow();
  const QPoint middle(view.width() / 2, view.height() / 2);
  QTest::mouseMove(&view, middle);
  const QString grown = view.hoverText();
  EXPECT_NEAR(readoutMm(grown), 4.0, 1.0) << grown.toStdString();
  EXPECT_TRUE(grown.contains("growth")) << grown.toStdString();
  EXPECT_TRUE(grown.contains("voxel (")) << grown.toStdString();
  EXPECT_TRUE(grown.contains("LPS (")) << grown.toStdString();
  // The cursor follows the hover: the 2D views pass through the pole.
  EXPECT_TRUE(panel.module().state().cursorValid);
  EXPECT_NEAR(glm::dot(panel.module().state().cursor - centre, axis), 14.0, 1.5);

  panel.model().setChange(1, 1, 0); // time point 2 to 1: the pole shrinks
  view.cancelRender();
  EXPECT_TRUE(view.caption().contains("time point 2 (before)")) << view.caption().toStdString();
  view.renderNow();
  QTest::mouseMove(&view, middle + QPoint(1, 0));
  QTest::mouseMove(&view, middle);
  const QString shrunk = view.hoverText();
  EXPECT_NEAR(readoutMm(shrunk), -4.0, 1.0) << shrunk.toStdString();
  EXPECT_TRUE(shrunk.contains("shrinkage")) << shrunk.toStdString();
}
