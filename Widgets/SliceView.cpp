#include "SliceView.h"

#include "ImageConversion.h"

#include <QPainter>

namespace tv {

SliceView::SliceView(ComparisonStateModel& model, SliceAxis axis, QWidget* parent) : QWidget(parent), model_(model), axis_(axis) {
  setMinimumSize(120, 120);
  for (auto signal : {&ComparisonStateModel::studyChanged, &ComparisonStateModel::cursorChanged, &ComparisonStateModel::lensChanged})
    connect(&model_, signal, this, &SliceView::refresh);
}

void SliceView::refresh() {
  if (!model_.module().loaded()) return;
  slice_ = model_.module().slices()[int(axis_)];
  image_ = toQImage(model_.module().renderSlice(axis_));
  update();
}

void SliceView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) return;
  // Keep the physical aspect ratio of the slice.
  const Geometry& g = model_.module().context().geometry;
  const int u = axis_ == SliceAxis::Sagittal ? 1 : 0, v = axis_ == SliceAxis::Axial ? 1 : 2;
  const double w = image_.width() * g.spacing[std::size_t(u)], h = image_.height() * g.spacing[std::size_t(v)];
  const double s = std::min(width() / w, height() / h);
  const QRectF target((width() - w * s) / 2, (height() - h * s) / 2, w * s, h * s);
  painter.drawImage(target, image_);
  painter.setPen(Qt::white);
  const char* names[3] = {"sagittal", "coronal", "axial"};
  painter.drawText(QPointF(6, 16), QString("%1 %2").arg(names[int(axis_)]).arg(slice_));
}

} // namespace tv
