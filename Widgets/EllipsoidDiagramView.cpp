#include "EllipsoidDiagramView.h"

#include "ImageConversion.h"

#include <QPainter>

namespace tv {

EllipsoidDiagramView::EllipsoidDiagramView(ComparisonStateModel& model, QWidget* parent)
    : QWidget(parent), model_(model),
      scheduler_([this](bool) { return job(); }, [this](Scheduler::Scheduled&& f) { show(std::move(f)); }) {
  setMinimumSize(120, 120);
  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (model_.affects(parts, ComparisonView::Ellipsoids)) schedule();
  });
}

EllipsoidDiagramView::~EllipsoidDiagramView() = default;

void EllipsoidDiagramView::cancelRender() { scheduler_.cancel(); }

void EllipsoidDiagramView::renderNow() { scheduler_.renderNow(false); }

EllipsoidDiagramView::Scheduler::Job EllipsoidDiagramView::job() const {
  if (!model_.module().loaded()) return {};
  // The request is a copy made on the UI thread (the ellipsoids are computed here once per
  // time point); the worker reads only it.
  const EllipsoidDiagramRequest r = model_.module().ellipsoidDiagramRequest(std::max(1, width()), std::max(1, height()));
  return [r](ProgressReporter& progress) { return Frame{renderEllipsoidDiagram(r, progress), r.ellipsoids.size()}; };
}

void EllipsoidDiagramView::schedule() {
  if (!model_.module().loaded() || !isVisible()) return;
  scheduler_.request(false);
}

void EllipsoidDiagramView::show(Scheduler::Scheduled&& f) {
  last_ = std::move(f.frame.image);
  count_ = f.frame.ellipsoids;
  image_ = toQImage(last_);
  update();
}

void EllipsoidDiagramView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (!image_.isNull()) painter.drawImage(rect(), image_);
  if (model_.module().loaded() && !image_.isNull() && count_ == 0) {
    painter.setPen(Qt::lightGray);
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, "no ellipsoids: no selected region");
  }
}

void EllipsoidDiagramView::resizeEvent(QResizeEvent*) { schedule(); }

} // namespace tv
