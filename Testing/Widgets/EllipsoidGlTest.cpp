// The ellipsoid diagram's VTK rendering (OpenGL under Xvfb + Mesa): colour inside the lens,
// grey outside it, and order-independent transparency showing a far ellipsoid through a
// near one.
#include "Fixtures/TestFixtures.h"

#include "EllipsoidDiagramView.h"

#include <QApplication>
#include <gtest/gtest.h>

using namespace tv;

bool waitForXDisplay(double seconds); // WaitForDisplay.cpp (Xlib's macros stay out of here)

namespace {

TumorComparison::ComponentEllipsoid ellipsoidAt(const glm::dvec3& centre, const glm::dvec3& radii, int mask) {
  TumorComparison::ComponentEllipsoid e;
  e.ellipsoid.center = centre;
  e.ellipsoid.radii = radii;
  e.mask = mask;
  return e;
}

EllipsoidScene scene() {
  EllipsoidScene s;
  s.camera.eye = glm::dvec3(0, -200, 0);
  s.camera.target = glm::dvec3(0.0);
  s.camera.up = glm::dvec3(0, 0, 1);
  s.width = s.height = 96;
  s.lensCentre = glm::dvec3(0.0);
  s.lensRadiusMm = 100;
  return s;
}

QColor centre(const QImage& image) { return image.pixelColor(image.width() / 2, image.height() / 2); }

} // namespace

TEST(EllipsoidDiagram, Inside_the_lens_ellipsoids_take_their_mask_colour_and_outside_it_grey) {
  ASSERT_TRUE(ellipsoidRenderingAvailable()) << "run under xvfb-run";
  EllipsoidScene s = scene();
  s.ellipsoids = {ellipsoidAt(glm::dvec3(0.0), glm::dvec3(20, 15, 10), 1)};
  s.opacity = {1.0};
  const QColor red = centre(renderEllipsoids(s));
  EXPECT_GT(red.red(), 80);
  EXPECT_LT(red.green(), 0.3 * red.red());
  s.lensCentre = glm::dvec3(500, 0, 0); // the lens elsewhere: the whole ellipsoid is outside
  const QColor grey = centre(renderEllipsoids(s));
  EXPECT_GT(grey.red(), 40);
  EXPECT_NEAR(grey.red(), grey.green(), 8);
  EXPECT_NEAR(grey.green(), grey.blue(), 8);
  // A corner pixel sees nothing.
  EXPECT_EQ(renderEllipsoids(s).pixelColor(0, 0), QColor(0, 0, 0));
}

TEST(EllipsoidDiagram, A_far_ellipsoid_shows_through_a_transparent_near_one) {
  ASSERT_TRUE(ellipsoidRenderingAvailable()) << "run under xvfb-run";
  EllipsoidScene s = scene();
  s.ellipsoids = {ellipsoidAt(glm::dvec3(0, -40, 0), glm::dvec3(20, 5, 20), 2), ellipsoidAt(glm::dvec3(0, 40, 0), glm::dvec3(20, 5, 20), 1)};
  s.opacity = {0.4, 1.0};
  const QColor both = centre(renderEllipsoids(s));
  EXPECT_GT(both.red(), 40);   // the far red one, through
  EXPECT_GT(both.green(), 40); // the near green one
  s.opacity = {1.0, 1.0};      // opaque near one: the far one is hidden
  const QColor near = centre(renderEllipsoids(s));
  EXPECT_LT(near.red(), 20);
  EXPECT_GT(near.green(), 60);
}

int main(int argc, char** argv) {
  // Under load the X server xvfb-run starts may not accept connections yet (seen once in
  // CI: "bad X server connection"); wait up to 20 s for it before VTK opens its window.
  waitForXDisplay(20.0);
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
