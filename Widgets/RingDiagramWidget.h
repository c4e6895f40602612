#pragma once
/// The overlap ring diagram (thesis figure 7.5) of the shown time point, with the bar of
/// mask sizes beneath. Click a segment to select or deselect its region (the TIC draws the
/// selected ones opaque); hovering shows its size in mL and voxels; segments with voxels
/// inside the lens are outlined in white; regions not selected are drawn dimmed; every
/// segment is labelled (name and share) and stippled lines separate segments of one mask. The
/// geometry is Logic's RingDiagram.
#include "ComparisonStateModel.h"

#include <QWidget>

namespace tv {

class RingDiagramWidget : public QWidget {
  Q_OBJECT
public:
  explicit RingDiagramWidget(ComparisonStateModel& model, QWidget* parent = nullptr);
  /// Widget position of a point of the unit ring (centre 0, y up).
  QPointF toWidget(double x, double y) const;
  /// The region code under a widget position, or 0.
  int codeAt(const QPointF& position) const;
  const QString& hoverText() const { return hoverText_; }
  QSize sizeHint() const override { return {260, 320}; }

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;

private:
  double scale() const;
  QPointF centre() const;
  ComparisonStateModel& model_;
  QString hoverText_;
  std::array<bool, 8> inLens_{};
};

} // namespace tv
