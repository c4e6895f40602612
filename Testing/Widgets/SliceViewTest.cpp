// The 2D views' interaction under the offscreen Qt platform, driven with QTest events: the
// wheel and Page keys scroll one slice, a right drag changes the window/level mapping (Shift:
// the fused PET's), the hover readout gives every series' value at a known voxel, Ctrl+wheel
// zooms about the mouse and a middle drag pans, the background and presets switch.
#include "Fixtures/TestFixtures.h"

#include "TumorComparisonPanel.h"

#include <QApplication>
#include <QTest>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

using namespace tv;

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
} // namespace

namespace {
/// A context whose value is its voxel's i + 100 j + 1000 k (known at every voxel), 2 mm
/// slices, with a T1+T2 block in one corner, shown in a panel.
struct GradientPanel {
  TumorComparisonPanel panel;
  GradientPanel() {
    const Geometry g = test::makeGeometry(40, 30, 20, {1, 1, 2});
    ImageF context = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i + 100 * j + 1000 * k); });
    ImageU8 index(g, 0);
    for (std::size_t k = 0; k < 5; ++k)
      for (std::size_t j = 0; j < 5; ++j)
        for (std::size_t i = 0; i < 5; ++i) index.at(i, j, k) = 3;
    panel.module().load(std::move(context), std::move(index));
    showLoaded(panel);
  }
  SliceView& axial() { return panel.slice(SliceAxis::Axial); }
};

void wheel(QWidget& widget, int delta, Qt::KeyboardModifiers modifiers = Qt::NoModifier, std::optional<QPointF> where = std::nullopt) {
  const QPointF at = where.value_or(QPointF(widget.width() / 2.0, widget.height() / 2.0));
  QWheelEvent event(at, widget.mapToGlobal(at.toPoint()), QPoint(), QPoint(0, delta), Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&widget, &event);
}

void drag(QWidget& widget, Qt::MouseButton button, Qt::KeyboardModifiers modifiers, QPoint from, QPoint to) {
  QTest::mousePress(&widget, button, modifiers, from);
  QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, button, modifiers);
  QApplication::sendEvent(&widget, &move);
  QTest::mouseRelease(&widget, button, modifiers, to);
}
} // namespace

TEST(SliceView, The_mouse_wheel_and_page_keys_scroll_one_slice_of_the_context_spacing_along_the_normal) {
  GradientPanel p;
  SliceView& axial = p.axial();
  const int before = axial.slice();
  const double z = p.panel.module().slicePoint().z;
  ASSERT_GT(before, 0);
  wheel(axial, 120);
  EXPECT_EQ(axial.slice(), before + 1);
  EXPECT_NEAR(p.panel.module().slicePoint().z, 2 * std::round(z / 2) + 2, 1e-9); // the axial spacing is 2 mm
  QTest::keyClick(&axial, Qt::Key_PageDown);
  QTest::keyClick(&axial, Qt::Key_PageDown);
  EXPECT_EQ(axial.slice(), before - 1);
  // The coronal view steps 1 mm (its normal's spacing) and the axial plane stays.
  SliceView& coronal = p.panel.slice(SliceAxis::Coronal);
  const double y = p.panel.module().slicePoint().y;
  wheel(coronal, -120);
  EXPECT_NEAR(p.panel.module().slicePoint().y, std::round(y) - 1, 1e-9);
  EXPECT_EQ(axial.slice(), before - 1);
  // Scrolling stops at the last slice.
  for (int n = 0; n < 30; ++n) wheel(axial, 120);
  EXPECT_EQ(axial.slice(), 19);
}

TEST(SliceView, A_right_drag_widens_the_window_and_the_grey_of_a_known_voxel_follows_the_new_mapping) {
  GradientPanel p;
  SliceView& axial = p.axial();
  const double lo = p.panel.module().windowLo(), hi = p.panel.module().windowHi();
  const QPoint from(axial.width() / 2, axial.height() / 2), to = from + QPoint(axial.width() / 2, 0);
  QTest::mousePress(&axial, Qt::RightButton, Qt::NoModifier, from);
  QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::RightButton, Qt::NoModifier);
  QApplication::sendEvent(&axial, &move);
  QTest::mouseRelease(&axial, Qt::RightButton, Qt::NoModifier, to);
  const double newLo = p.panel.module().windowLo(), newHi = p.panel.module().windowHi();
  // About half a widget width to the right: the window grows by about sqrt(2) (one width
  // doubles it) about the same level.
  EXPECT_NEAR(newHi - newLo, (hi - lo) * std::pow(2.0, double(to.x() - from.x()) / axial.width()), 1e-6 * (hi - lo));
  EXPECT_NEAR(newLo + newHi, lo + hi, 1e-6 * (hi - lo));
  // A voxel well inside (no mask there): its grey is (value - lo) / (hi - lo) of the new window.
  const glm::dvec3 voxel(30, 20, 2 * std::round(p.panel.module().slicePoint().z / 2));
  const glm::dvec2 uv = axial.grid().worldToPixel(voxel);
  const double value = 30 + 100 * 20 + 1000 * voxel.z / 2;
  const int grey = qRed(axial.image().pixel(int(std::lround(uv.x)), int(std::lround(uv.y))));
  EXPECT_NEAR(grey, 255 * std::clamp((value - newLo) / (newHi - newLo), 0.0, 1.0), 1.0);
  EXPECT_GT(std::abs(grey - 255 * std::clamp((value - lo) / (hi - lo), 0.0, 1.0)), 3); // and not the old one
}

TEST(SliceView, Hovering_shows_the_value_and_the_regions_at_a_known_voxel) {
  GradientPanel p;
  SliceView& axial = p.axial();
  const double z = 2 * std::round(p.panel.module().slicePoint().z / 2);
  QTest::mouseMove(&axial, axial.toWidget({17, 9, z}).toPoint());
  EXPECT_TRUE(axial.hoverText().endsWith(": T1 " + QString::number(17 + 900 + 1000 * z / 2))) << axial.hoverText().toStdString();
  EXPECT_FALSE(axial.hoverText().contains(" in ")) << axial.hoverText().toStdString(); // no region there
  // In the T1+T2 block on a slice through it.
  p.panel.model().setCursor({2, 2, 4});
  QTest::mouseMove(&axial, axial.toWidget({3, 1, 4}).toPoint());
  EXPECT_TRUE(axial.hoverText().contains(QString::number(3 + 100 + 2000))) << axial.hoverText().toStdString();
  EXPECT_TRUE(axial.hoverText().endsWith("in T1+T2")) << axial.hoverText().toStdString();
  // Left click moves the cursor there: the coronal and sagittal planes pass through it.
  QTest::mouseClick(&axial, Qt::LeftButton, Qt::NoModifier, axial.toWidget({12, 7, 4}).toPoint());
  EXPECT_EQ(p.panel.slice(SliceAxis::Coronal).slice(), 7);
  EXPECT_EQ(p.panel.slice(SliceAxis::Sagittal).slice(), 12);
}


TEST(SliceView, Ctrl_wheel_zooms_about_the_mouse_and_a_middle_drag_pans_the_image) {
  GradientPanel p;
  SliceView& axial = p.axial();
  const double z = 2 * std::round(p.panel.module().slicePoint().z / 2);
  const glm::dvec3 point(25, 10, z);
  const QPointF anchor = axial.toWidget(point);
  const int slice = axial.slice();
  const double fittedWidth = axial.toWidget({39, 0, z}).x() - axial.toWidget({0, 0, z}).x();
  wheel(axial, 240, Qt::ControlModifier, anchor); // two notches: x 1.25^2
  EXPECT_DOUBLE_EQ(axial.zoom(), 1.5625);
  EXPECT_EQ(axial.slice(), slice); // zooming scrolls nothing
  // 39 mm now span 1.5625 times the widget pixels, and the point under the mouse stayed.
  EXPECT_NEAR(axial.toWidget({39, 0, z}).x() - axial.toWidget({0, 0, z}).x(), 1.5625 * fittedWidth, 1e-6);
  EXPECT_NEAR(axial.toWidget(point).x(), anchor.x(), 1e-6);
  EXPECT_NEAR(axial.toWidget(point).y(), anchor.y(), 1e-6);
  const auto world = axial.worldAt(anchor);
  ASSERT_TRUE(world.has_value());
  EXPECT_LT(glm::length(*world - point), 1e-6);
  // A middle drag moves the image with the mouse.
  drag(axial, Qt::MiddleButton, Qt::NoModifier, anchor.toPoint(), anchor.toPoint() + QPoint(30, -20));
  EXPECT_NEAR(axial.toWidget(point).x(), anchor.x() + 30, 1e-6);
  EXPECT_NEAR(axial.toWidget(point).y(), anchor.y() - 20, 1e-6);
  // Home fits again; zoom stays within 1..16.
  QTest::keyClick(&axial, Qt::Key_Home);
  EXPECT_DOUBLE_EQ(axial.zoom(), 1.0);
  EXPECT_NEAR(axial.toWidget({39, 0, z}).x() - axial.toWidget({0, 0, z}).x(), fittedWidth, 1e-6);
  wheel(axial, -360, Qt::ControlModifier);
  EXPECT_DOUBLE_EQ(axial.zoom(), 1.0);
  for (int n = 0; n < 20; ++n) wheel(axial, 120, Qt::ControlModifier);
  EXPECT_DOUBLE_EQ(axial.zoom(), 16.0);
}

TEST(SliceView, The_readout_lists_T2_and_PET_in_SUV_at_a_known_voxel_and_the_PET_fused_over_the_T1_has_its_own_window) {
  GradientPanel p;
  TumorComparison& module = p.panel.module();
  const Geometry& g = module.context().geometry;
  TumorComparison::SeriesVolume t2;
  t2.kind = SeriesT2;
  t2.volume.image = test::makeVolume(g, [](std::size_t i, std::size_t, std::size_t) { return float(5 * i); });
  module.addSeries(std::move(t2));
  TumorComparison::SeriesVolume pet;
  pet.kind = SeriesPet;
  pet.volume.image = test::makeVolume(g, [](std::size_t, std::size_t j, std::size_t) { return float(0.25 * double(j)); });
  pet.volume.suv = true;
  pet.volume.unit = "SUV";
  module.addSeries(std::move(pet));
  p.panel.model().studyLoaded();
  SliceView& axial = p.axial();
  const double z = 2 * std::round(module.slicePoint().z / 2);
  QTest::mouseMove(&axial, axial.toWidget({17, 9, z}).toPoint());
  const QString text = axial.hoverText();
  EXPECT_TRUE(text.contains("T1 " + QString::number(17 + 900 + 1000 * z / 2))) << text.toStdString();
  EXPECT_TRUE(text.contains("T2 85")) << text.toStdString();
  EXPECT_TRUE(text.contains("PET 2.25 SUV")) << text.toStdString();
  // PET over T1: a Shift + right drag changes the PET's window, not the T1's.
  p.panel.model().setBackground(SliceBackground::PetOverT1);
  const ValueWindow t1Before{module.windowLo(), module.windowHi()};
  const ValueWindow petBefore = module.fusionWindow();
  EXPECT_DOUBLE_EQ(petBefore.hi, 6); // SUV 0..6
  const QPoint from(axial.width() / 2, axial.height() / 2);
  drag(axial, Qt::RightButton, Qt::ShiftModifier, from, from + QPoint(axial.width(), 0));
  EXPECT_NEAR(module.fusionWindow().width(), 2 * petBefore.width(), 1e-9); // one widget width doubles it
  EXPECT_DOUBLE_EQ(module.windowLo(), t1Before.lo);
  EXPECT_DOUBLE_EQ(module.windowHi(), t1Before.hi);
  // The fused pixel at a known voxel: 0.5 grey of the T1 window + 0.5 hot of the PET's.
  const glm::dvec3 voxel(30, 20, z);
  const glm::dvec2 uv = axial.grid().worldToPixel(voxel);
  const QRgb rgb = axial.image().pixel(int(std::lround(uv.x)), int(std::lround(uv.y)));
  const double grey = std::clamp((30 + 2000 + 1000 * z / 2 - t1Before.lo) / t1Before.width(), 0.0, 1.0);
  const double t = (0.25 * 20 - module.fusionWindow().lo) / module.fusionWindow().width();
  EXPECT_NEAR(qRed(rgb), 255 * (0.5 * grey + 0.5 * std::clamp(3 * t, 0.0, 1.0)), 1.0);
  EXPECT_NEAR(qGreen(rgb), 255 * (0.5 * grey + 0.5 * std::clamp(3 * t - 1, 0.0, 1.0)), 1.0);
  // A preset for the background: pet-suv sets the PET's window back to 0..6.
  EXPECT_TRUE(p.panel.model().applyWindowPreset("pet-suv"));
  EXPECT_DOUBLE_EQ(module.fusionWindow().hi, 6);
  // The T2 background shows the T2 in its own window.
  p.panel.model().setBackground(SliceBackground::T2);
  EXPECT_EQ(module.backgroundKind(), SeriesT2);
  p.panel.model().setWindow(0, 200);
  const QRgb t2Pixel = axial.image().pixel(int(std::lround(uv.x)), int(std::lround(uv.y)));
  EXPECT_NEAR(qRed(t2Pixel), 255 * (5 * 30) / 200.0, 1.0);
}

