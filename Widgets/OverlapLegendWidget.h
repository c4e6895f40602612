#pragma once
/// The colour legend of the TumorComparison window, shared by every view: T1 red, T2 green,
/// PET blue and their overlaps as the sums (yellow, magenta, cyan, white), the red lens ring
/// and the grey of tumor outside the lens in the ellipsoid diagram ("outside the lens"). Names and colours are
/// Logic's (overlapColour, overlapColourName), so no view can disagree with it.
#include <QWidget>

namespace tv {

class OverlapLegendWidget : public QWidget {
  Q_OBJECT
public:
  explicit OverlapLegendWidget(QWidget* parent = nullptr);
  /// The legend's entries as text, in drawing order ("T1 red", ..., "lens ring", ...).
  static QStringList entries();
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override { return sizeHint(); }

protected:
  int rowHeight() const;
  void paintEvent(QPaintEvent*) override;
};

} // namespace tv
