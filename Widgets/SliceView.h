#pragma once
/// One 2D view (axial, coronal or sagittal) of TumorComparison, resliced along the patient
/// axes in the radiological convention (Logic's PatientSlicer): the context with the masks in
/// the overlap colours and the lens circle, the orientation letters at the four edges, the
/// plane's position (mm) and slice number, a scale bar, and the value under the mouse.
///  - mouse wheel, Page Up / Page Down: one slice (the context's spacing along the normal);
///  - left press / drag: the cursor moves there (the other views follow);
///  - right drag: window (horizontal, wider to the right) and level (vertical, higher down);
///  - hover: the context's value and the regions at that point.
/// The slice passes through the module's slicePoint() (cursor, else the lens centre).
#include "ComparisonStateModel.h"

#include <QImage>
#include <QWidget>

#include <optional>

namespace tv {

class SliceView : public QWidget {
  Q_OBJECT
public:
  SliceView(ComparisonStateModel& model, SliceAxis axis, QWidget* parent = nullptr);
  /// The slice number (0-based) shown, -1 before a study is loaded.
  int slice() const { return slice_; }
  const QImage& image() const { return image_; }
  const PatientSliceGrid& grid() const { return grid_; }
  /// The world point (LPS mm) on the plane under a widget position; none outside the image.
  std::optional<glm::dvec3> worldAt(const QPointF& position) const;
  /// The widget position of a world point's projection onto the plane.
  QPointF toWidget(const glm::dvec3& world) const;
  /// The hover readout ("L 3.0 P 12.0 S 40.0 mm: 87.2 T1+T2"), empty when not over the image.
  const QString& hoverText() const { return hover_; }
  /// Scrolls by `slices` slices along the plane normal (positive toward L, P or S).
  void scroll(int slices);

protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent*) override;

private:
  void refresh();
  QRectF imageRect() const;
  void updateHover(const QPointF& position);
  ComparisonStateModel& model_;
  SliceAxis axis_;
  int slice_ = -1;
  QImage image_;
  PatientSliceGrid grid_;
  SliceAnnotation annotation_;
  QString hover_;
  std::optional<QPointF> hoverAt_;
  /// Right drag: where it started and the window then.
  std::optional<QPoint> windowDragStart_;
  double dragLo_ = 0, dragHi_ = 1;
  int wheelRemainder_ = 0;
};

} // namespace tv
