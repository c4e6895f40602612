#pragma once
/// One 2D view (axial, coronal or sagittal) of TumorComparison: the context slice with the
/// masks in the overlap colours and the lens circle; the slice follows the cursor.
#include "ComparisonStateModel.h"

#include <QImage>
#include <QWidget>

namespace tv {

class SliceView : public QWidget {
  Q_OBJECT
public:
  SliceView(ComparisonStateModel& model, SliceAxis axis, QWidget* parent = nullptr);
  int slice() const { return slice_; }
  const QImage& image() const { return image_; }

protected:
  void paintEvent(QPaintEvent*) override;

private:
  void refresh();
  ComparisonStateModel& model_;
  SliceAxis axis_;
  int slice_ = -1;
  QImage image_;
};

} // namespace tv
