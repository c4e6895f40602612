#include "EllipsoidDiagramView.h"

#include "ImageConversion.h"

#include <QPainter>
#include <QtConcurrent>

namespace tv {

namespace {
class CancelToken final : public ProgressReporter {
public:
  void report(double, const std::string&) override {}
};
} // namespace

EllipsoidDiagramView::EllipsoidDiagramView(ComparisonStateModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  setMinimumSize(120, 120);
  connect(&watcher_, &QFutureWatcher<RenderResult>::finished, this, &EllipsoidDiagramView::finished);
  for (auto signal : {&ComparisonStateModel::studyChanged, &ComparisonStateModel::lensChanged, &ComparisonStateModel::cameraChanged,
                      &ComparisonStateModel::selectionChanged})
    connect(&model_, signal, this, &EllipsoidDiagramView::schedule);
}

EllipsoidDiagramView::~EllipsoidDiagramView() { cancelRender(); }

void EllipsoidDiagramView::cancelRender() {
  pending_ = false;
  if (inFlight_) inFlight_->requestCancel();
  watcher_.waitForFinished();
}

void EllipsoidDiagramView::renderNow() {
  if (!model_.module().loaded()) return;
  watcher_.waitForFinished();
  const EllipsoidDiagramRequest r = model_.module().ellipsoidDiagramRequest(std::max(1, width()), std::max(1, height()));
  count_ = r.ellipsoids.size();
  last_ = renderEllipsoidDiagram(r);
  image_ = toQImage(last_);
  update();
}

void EllipsoidDiagramView::schedule() {
  if (!model_.module().loaded() || !isVisible()) return;
  if (watcher_.isRunning()) {
    pending_ = true; // the one in flight is stale: cancel it, render again when it ends
    if (inFlight_) inFlight_->requestCancel();
    return;
  }
  // The request is a copy made on the UI thread (the ellipsoids are computed here once per
  // time point); the worker sees no state.
  const EllipsoidDiagramRequest r = model_.module().ellipsoidDiagramRequest(std::max(1, width()), std::max(1, height()));
  pendingCount_ = r.ellipsoids.size();
  inFlight_ = std::make_unique<CancelToken>();
  ProgressReporter* token = inFlight_.get();
  watcher_.setFuture(QtConcurrent::run([r, token] {
    try {
      return renderEllipsoidDiagram(r, *token);
    } catch (const Cancelled&) {
      return RenderResult{};
    }
  }));
}

void EllipsoidDiagramView::finished() {
  RenderResult result = watcher_.result();
  if (result.width > 0) {
    last_ = std::move(result);
    count_ = pendingCount_;
    image_ = toQImage(last_);
    update();
  }
  if (pending_) {
    pending_ = false;
    schedule();
  }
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
