#pragma once
/// One 2D view (axial, coronal or sagittal) of TumorComparison, resliced along the patient
/// axes in the radiological convention (Logic's PatientSlicer): the context with the masks in
/// the overlap colours and the lens circle, the orientation letters at the four edges, the
/// plane's position (mm) and slice number, a scale bar, and the value under the mouse.
///  - mouse wheel, Page Up / Page Down: one slice (the context's spacing along the normal);
///  - left press / drag: the cursor moves there (the other views follow);
///  - right drag: window (horizontal, wider to the right) and level (vertical, higher down) of
///    the background; with Shift, of the PET fused over the T1;
///  - Ctrl + wheel: zoom (x1.25 a notch, 1..16, about the mouse); middle drag: pan;
///    Home: fit again;
///  - hover: the value of every loaded series of the shown time point at that point (T1, T2,
///    PET in SUV when available) and the regions there.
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
  /// The hover readout ("L 3.0 P 12.0 S 40.0 mm: T1 87.2  T2 310  PET 2.41 SUV  in T1+T2"),
  /// empty when not over the image.
  const QString& hoverText() const { return hover_; }
  /// Scrolls by `slices` slices along the plane normal (positive toward L, P or S).
  void scroll(int slices);
  /// Zoom (1 = the image fitted to the widget) and pan (widget pixels).
  double zoom() const { return zoom_; }
  QPointF pan() const { return pan_; }
  /// Zooms to `zoom` (clamped to 1..16) keeping the image point under `anchor` (widget
  /// coordinates) where it is.
  void setZoom(double zoom, const QPointF& anchor);
  void resetView();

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
  QRectF fittedRect() const;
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
  bool dragFusion_ = false;
  std::optional<QPoint> panDragStart_;
  QPointF panAtDragStart_;
  double zoom_ = 1;
  QPointF pan_{0, 0};
  int wheelRemainder_ = 0;
};

} // namespace tv
