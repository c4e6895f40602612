// TumorComparison's widgets under the offscreen Qt platform, driven with QTest mouse events:
// the ring diagram selects what the TIC shows, the lens ring drags, hovering moves the 2D
// views, the ruler measures a known distance; and a screenshot regression of the main window.
#include "Fixtures/ImageBaseline.h"
#include "CubeScene.h"
#include "Fixtures/TestFixtures.h"

#include "IO/PngIO.h"
#include "Fixtures/SampleStudyFixture.h"
#include "IlluminationLabPanel.h"
#include "TumorComparisonPanel.h"

#include <QApplication>
#include <QTest>
#include <QWheelEvent>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace tv;
using tv::test::loadCube;

namespace {

/// Shows a panel whose module holds a study, with no 3D render left running.
void showLoaded(TumorComparisonPanel& panel) {
  panel.model().studyLoaded();
  panel.resize(1200, 800);
  panel.show();
  QTest::qWait(50);
  panel.closeupView().cancelRender();
  panel.contextView().cancelRender();
}

struct Panel {
  TumorComparisonPanel panel;
  Panel() {
    loadCube(panel.module());
    showLoaded(panel);
  }
};

} // namespace

TEST(Widgets, Clicking_a_ring_segment_toggles_its_region_in_the_closeup_selection) {
  Panel p;
  RingDiagramWidget& ring = p.panel.ring();
  const RingDiagram geometry = p.panel.module().ring();
  ASSERT_FALSE(geometry.bands.empty());
  // The widget draws the statistics' ring: each band's middle maps back to its region.
  for (const RingBand& b : geometry.bands) {
    const double a = 0.5 * (b.startRad + b.endRad), r = 0.5 * (b.innerRadius + b.outerRadius);
    const QPointF at = ring.toWidget(r * std::cos(a), r * std::sin(a));
    ASSERT_EQ(ring.codeAt(at), b.code);
  }
  const RingBand& t1 = geometry.bands.front();
  const double a = 0.5 * (t1.startRad + t1.endRad), r = 0.5 * (t1.innerRadius + t1.outerRadius);
  const QPoint click = ring.toWidget(r * std::cos(a), r * std::sin(a)).toPoint();
  ASSERT_TRUE(p.panel.model().state().selected[std::size_t(t1.code)]);
  QTest::mouseClick(&ring, Qt::LeftButton, Qt::NoModifier, click);
  EXPECT_FALSE(p.panel.model().state().selected[std::size_t(t1.code)]);
  EXPECT_FALSE(p.panel.module().closeupRequest(8, 8).selected[std::size_t(t1.code)]); // what the TIC renders
  QTest::mouseMove(&ring, click);
  EXPECT_TRUE(ring.hoverText().contains("voxels"));
  QTest::mouseClick(&ring, Qt::LeftButton, Qt::NoModifier, click);
  EXPECT_TRUE(p.panel.model().state().selected[std::size_t(t1.code)]);
}

TEST(Widgets, Dragging_the_lens_ring_in_the_closeup_changes_the_lens_radius) {
  Panel p;
  RenderView& tic = p.panel.closeupView();
  tic.renderNow();
  const double before = p.panel.model().state().lensRadiusMm;
  const glm::dvec3 ring = tic.lensRing();
  ASSERT_GT(ring.z, 10);
  const QPoint on(int(std::lround(ring.x + ring.z)), int(std::lround(ring.y)));
  const QPoint out(int(std::lround(ring.x + 1.5 * ring.z)), int(std::lround(ring.y)));
  QTest::mousePress(&tic, Qt::LeftButton, Qt::NoModifier, on);
  QTest::mouseMove(&tic, out);
  QTest::mouseRelease(&tic, Qt::LeftButton, Qt::NoModifier, out);
  tic.cancelRender();
  EXPECT_NEAR(p.panel.model().state().lensRadiusMm, 1.5 * before, 0.05 * before);
}

TEST(Widgets, A_lens_drag_re_renders_the_closeup_but_not_the_context_view_whose_ring_follows_in_its_paint) {
  Panel p;
  RenderView& tcv = p.panel.contextView();
  RenderView& tic = p.panel.closeupView();
  tcv.renderNow();
  tic.renderNow();
  const int contextRenders = tcv.renderCount(), closeupRenders = tic.renderCount();
  const glm::dvec3 before = tcv.lensRing();
  // Drag the closeup's ring outward in steps, as a mouse does.
  const glm::dvec3 ring = tic.lensRing();
  ASSERT_GT(ring.z, 10);
  QTest::mousePress(&tic, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(ring.x + ring.z)), int(std::lround(ring.y))));
  for (int step = 1; step <= 5; ++step)
    QTest::mouseMove(&tic, QPoint(int(std::lround(ring.x + ring.z * (1 + 0.06 * step))), int(std::lround(ring.y))));
  QTest::mouseRelease(&tic, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(ring.x + 1.3 * ring.z)), int(std::lround(ring.y))));
  tic.waitForRender();
  QTest::qWait(20);
  tic.cancelRender();
  EXPECT_GT(tic.renderCount(), closeupRenders); // the closeup frames the lens: it renders
  EXPECT_EQ(tcv.renderCount(), contextRenders); // the context view's request holds no lens
  // Its ring is the new lens's, drawn over the old frame: red on the new circle, not on the old.
  const glm::dvec3 after = tcv.lensRing();
  ASSERT_GT(after.z, before.z + 2);
  const QImage shown = tcv.grab().toImage();
  // The fraction of a circle's points inside the view that are drawn ring-red.
  auto redOn = [&](const glm::dvec3& circle) {
    int inside = 0, red = 0;
    for (int degree = 0; degree < 360; ++degree) {
      const int x = int(std::lround(circle.x + circle.z * std::cos(degree * M_PI / 180)));
      const int y = int(std::lround(circle.y + circle.z * std::sin(degree * M_PI / 180)));
      if (x < 0 || y < 0 || x >= shown.width() || y >= shown.height()) continue;
      ++inside;
      const QRgb c = shown.pixel(x, y);
      red += qRed(c) > 200 && qGreen(c) < 60 && qBlue(c) < 60;
    }
    return inside > 30 ? double(red) / inside : -1.0;
  };
  EXPECT_GT(redOn(after), 0.9);
  EXPECT_GE(redOn(before), 0.0); // the old circle is in the view...
  EXPECT_LT(redOn(before), 0.1); // ...and no longer drawn
  // Clipped in front of the lens, the context view's request holds the lens: now it renders.
  p.panel.model().setContextClip(int(ContextClipMode::InFrontOfLens));
  tcv.cancelRender();
  const int clippedRenders = tcv.renderCount();
  p.panel.model().setLens(p.panel.model().state().lensCentre + glm::dvec3(2, 0, 0), 10);
  tcv.cancelRender();
  tic.cancelRender();
  EXPECT_EQ(tcv.renderCount(), clippedRenders + 1);
}

TEST(Widgets, Hovering_the_closeup_moves_the_slice_views_to_the_hit_point) {
  Panel p;
  RenderView& tic = p.panel.closeupView();
  tic.renderNow();
  // The centre of the view looks at the cube.
  const QPoint centre(tic.width() / 2, tic.height() / 2);
  const auto hit = tic.hitAt(centre);
  ASSERT_TRUE(hit.has_value());
  QTest::mouseMove(&tic, centre);
  EXPECT_TRUE(p.panel.model().state().cursorValid);
  EXPECT_LT(glm::length(p.panel.model().state().cursor - *hit), 1e-9);
  const glm::ivec3 expected = slicesThrough(p.panel.module().context().geometry, *hit);
  EXPECT_EQ(p.panel.slice(SliceAxis::Axial).slice(), expected.z);
  EXPECT_EQ(p.panel.slice(SliceAxis::Coronal).slice(), expected.y);
  EXPECT_EQ(p.panel.slice(SliceAxis::Sagittal).slice(), expected.x);
}

TEST(Widgets, The_ruler_reports_the_distance_between_two_points_of_a_known_face) {
  Panel p;
  // Look from anterior (-y) at the cube: its front face is the plane y = 13.5 mm.
  p.panel.model().setOrbit(0, 0);
  RenderView& tic = p.panel.closeupView();
  tic.renderNow();
  const QPoint a(tic.width() / 2 - 40, tic.height() / 2), b(tic.width() / 2 + 40, tic.height() / 2 + 30);
  QTest::mousePress(&tic, Qt::RightButton, Qt::NoModifier, a);
  QTest::mouseMove(&tic, b);
  QTest::mouseRelease(&tic, Qt::RightButton, Qt::NoModifier, b);
  ASSERT_TRUE(tic.rulerMm().has_value());
  // The analytic distance: each end's pixel ray meets the plane y = 13.5.
  const Camera camera = p.panel.module().closeupCamera();
  const RenderResult& image = tic.lastResult();
  auto onFace = [&](const QPoint& w) {
    const double x = double(w.x()) * image.width / tic.width(), y = double(w.y()) * image.height / tic.height();
    const Ray ray = camera.pixelRays(image.width, image.height)(std::floor(x), std::floor(y));
    return ray.origin + ray.direction * ((13.5 - ray.origin.y) / ray.direction.y);
  };
  const double expected = glm::length(onFace(b) - onFace(a));
  EXPECT_GT(expected, 5);
  // Hits are the first samples inside the face (0.5 mm steps): within half a step in depth.
  EXPECT_NEAR(*tic.rulerMm(), expected, 0.6);
}

TEST(Widgets, The_illumination_lab_renders_its_four_models_under_one_camera_and_an_orbit_rebuilds_nothing) {
  IlluminationLabPanel panel;
  panel.lab().load(test::makeVolume(test::makeGeometry(32, 32, 32, {1, 1, 1}), [](std::size_t i, std::size_t j, std::size_t k) {
    return std::hypot(double(i) - 15.5, double(j) - 15.5, double(k) - 15.5) < 9 ? 200.f : 0.f;
  }));
  panel.lab().transferFunction = "t1-skin";
  panel.setSlotModel(3, IlluminationModel::AmbientOcclusion);
  panel.resize(900, 700);
  panel.show();
  panel.renderNow();
  EXPECT_EQ(panel.lab().graph(IlluminationModel::ShadowVolume).counters().lightVolumeBuilds, 1);
  EXPECT_EQ(panel.lab().graph(IlluminationModel::AmbientOcclusion).counters().aoHistogramBuilds, 1);
  panel.lab().azimuthDeg += 40; // an orbit: every model reuses what it built
  panel.renderNow();
  EXPECT_EQ(panel.lab().graph(IlluminationModel::ShadowVolume).counters().lightVolumeBuilds, 1);
  EXPECT_EQ(panel.lab().graph(IlluminationModel::AmbientOcclusion).counters().aoHistogramBuilds, 1);
  EXPECT_TRUE(panel.status().contains("ambient-occlusion"));
}

TEST(Workstation, Main_window_screenshot_matches_its_baseline) {
  test::TempFolder folder;
  const std::string study = folder / "sample-study";
  test::writeSampleStudy(study);
  const std::string shot = folder / "workstation.png";
  // No display: every view, the ellipsoid diagram too, is CPU-rendered.
  const auto run = test::runCommand(std::string("env -u DISPLAY QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME=") + (folder / "config") + " " +
                                    TUMORVIS_WORKSTATION + " --study " + study + " --transforms " + study + "/truth --screenshot " + shot);
  ASSERT_EQ(run.status, 0) << run.err;
  const RgbImage actual = readPng(shot);
  test::expectMatchesBaseline(actual, TUMORVIS_BASELINE_DIR, "workstation-sample-study");
}

TEST(Workstation, Help_version_and_list_modules_need_no_display) {
  // Issue 14: without DISPLAY these aborted in QApplication's constructor (exit 134).
  const std::string headless = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM ";
  const auto help = test::runCommand(headless + TUMORVIS_WORKSTATION + " --help");
  EXPECT_EQ(help.status, 0) << help.err;
  EXPECT_NE(help.out.find("--list-modules"), std::string::npos) << help.out;
  const auto list = test::runCommand(headless + TUMORVIS_WORKSTATION + " --list-modules");
  EXPECT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("TumorComparison"), std::string::npos) << list.out;
  // A window without a display: one line saying so, exit 2, no abort.
  const auto window = test::runCommand(headless + TUMORVIS_WORKSTATION);
  EXPECT_EQ(window.status, 2) << window.err;
  EXPECT_EQ(test::lineCount(window.err), 1u) << window.err;
  EXPECT_NE(window.err.find("no display"), std::string::npos) << window.err;
}
