// The transfer-function editor under the offscreen Qt platform: dragging an opacity point
// changes the TF by the drag's distance in the axis units, saving writes JSON that the CLI's
// reader (TransferFunction::load, what `render --tf FILE` calls) reads back identically, the
// histogram counts the volume's voxels, points are added and removed by clicks.
#include "Fixtures/TestFixtures.h"

#include "TransferFunctionEditor.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace tv;

namespace {

/// A volume of values 0..255 (each i of a 256-wide row), 4096 voxels.
ImageF ramp() {
  return test::makeVolume(test::makeGeometry(256, 4, 4), [](std::size_t i, std::size_t, std::size_t) { return float(i); });
}

struct Editor {
  TransferFunctionEditor editor;
  Editor() {
    editor.setVolume(ramp());
    editor.resize(520, 260);
    editor.show();
    QTest::qWait(20);
  }
  QWidget& canvas() { return *editor.canvas(); }
  void drag(const QPointF& from, const QPointF& to) {
    QTest::mousePress(&canvas(), Qt::LeftButton, Qt::NoModifier, from.toPoint());
    QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&canvas(), &move);
    QTest::mouseRelease(&canvas(), Qt::LeftButton, Qt::NoModifier, to.toPoint());
  }
};

} // namespace

TEST(TransferFunctionEditor, Dragging_an_opacity_point_changes_the_TF_and_saving_gives_JSON_the_CLI_reads_back_identically) {
  Editor e;
  TransferFunctionEditor& editor = e.editor;
  TransferFunction tf;
  tf.color = {{0, {0, 0, 0}}, {128, {1, 0.5, 0.25}}, {255, {1, 1, 1}}};
  tf.opacity = {{0, 0}, {100, 0.04}, {200, 0.25}, {255, 0.4}};
  editor.setTransferFunction(tf);
  int changes = 0;
  QObject::connect(&editor, &TransferFunctionEditor::transferFunctionChanged, [&] { ++changes; });
  // Point 1 (100, 0.04): drag it 1/4 of the value axis to the right and to opacity 0.09
  // (the axis is square-root scaled: sqrt(0.09) = 0.3 of its height).
  const QPointF from = editor.opacityPointPosition(1);
  const QPointF axisStart = editor.opacityPointPosition(0); // x of value 0, y of opacity 0
  const double axisWidth = editor.opacityPointPosition(3).x() - axisStart.x(); // values 0..255
  const double axisHeight = (axisStart.y() - from.y()) / std::sqrt(0.04);
  const QPointF to(from.x() + axisWidth * 0.25, axisStart.y() - axisHeight * 0.3);
  e.drag(from, to);
  EXPECT_GT(changes, 0);
  const TransferFunction& edited = editor.transferFunction();
  ASSERT_EQ(edited.opacity.size(), 4u);
  const double pixel = 255.0 / axisWidth; // one widget pixel in values (mouse positions are whole pixels)
  EXPECT_NEAR(edited.opacity[1].x, 100 + 0.25 * 255, 1.5 * pixel);
  EXPECT_NEAR(std::sqrt(edited.opacity[1].alpha), 0.3, 1.5 / axisHeight);
  EXPECT_DOUBLE_EQ(edited.opacity[2].x, 200); // the others stay
  // A drag past the next point stops just before it: x stays increasing.
  e.drag(editor.opacityPointPosition(1), editor.opacityPointPosition(3) + QPointF(20, 0));
  EXPECT_LT(editor.transferFunction().opacity[1].x, 200);
  EXPECT_GT(editor.transferFunction().opacity[1].x, 199.9);
  // Saved and read back by the CLI's reader: every point identical.
  test::TempFolder folder;
  editor.save(folder / "edited.json");
  const TransferFunction back = TransferFunction::load(folder / "edited.json");
  ASSERT_EQ(back.opacity.size(), editor.transferFunction().opacity.size());
  ASSERT_EQ(back.color.size(), editor.transferFunction().color.size());
  for (std::size_t i = 0; i < back.opacity.size(); ++i) {
    EXPECT_EQ(back.opacity[i].x, editor.transferFunction().opacity[i].x);
    EXPECT_EQ(back.opacity[i].alpha, editor.transferFunction().opacity[i].alpha);
  }
  for (std::size_t i = 0; i < back.color.size(); ++i) {
    EXPECT_EQ(back.color[i].x, editor.transferFunction().color[i].x);
    EXPECT_EQ(back.color[i].rgb, editor.transferFunction().color[i].rgb);
  }
  EXPECT_EQ(back.fingerprint(), editor.transferFunction().fingerprint());
  // A folder is not a file: refused, nothing written.
  EXPECT_THROW(editor.save(folder.path()), InputError);
}

TEST(TransferFunctionEditor, The_histogram_counts_every_voxel_and_clicks_add_and_remove_points) {
  Editor e;
  TransferFunctionEditor& editor = e.editor;
  const auto& h = editor.histogram();
  EXPECT_DOUBLE_EQ(std::accumulate(h.begin(), h.end(), 0.0), 256.0 * 16);
  EXPECT_DOUBLE_EQ(editor.domainLo(), 0);
  EXPECT_DOUBLE_EQ(editor.domainHi(), 255);
  ASSERT_TRUE(editor.loadPreset("t1-skin"));
  EXPECT_EQ(editor.transferFunction().fingerprint(), TransferFunction::load("t1-skin").fingerprint());
  const std::size_t before = editor.transferFunction().opacity.size();
  // A double click between two points adds one there; a right click on it removes it.
  const QPointF a = editor.opacityPointPosition(2), b = editor.opacityPointPosition(3);
  const QPoint between(int((a.x() + b.x()) / 2), int((a.y() + b.y()) / 2) - 10);
  QTest::mouseDClick(editor.canvas(), Qt::LeftButton, Qt::NoModifier, between);
  ASSERT_EQ(editor.transferFunction().opacity.size(), before + 1);
  QTest::mouseClick(editor.canvas(), Qt::RightButton, Qt::NoModifier, editor.opacityPointPosition(3).toPoint());
  EXPECT_EQ(editor.transferFunction().opacity.size(), before);
  std::string why;
  EXPECT_FALSE(editor.loadPreset("no-such-preset", &why));
  EXPECT_NE(why.find("no-such-preset"), std::string::npos) << why;
}

// main: SliceViewTest.cpp (one QApplication for the executable).
