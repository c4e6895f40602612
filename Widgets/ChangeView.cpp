#include "ChangeView.h"

#include "Comparison/ChangeColourMap.h"
#include "ImageConversion.h"

#include <QMouseEvent>
#include <QPainter>
#include <QtConcurrent>

#include <chrono>
#include <cmath>

namespace tv {

namespace {
class CancelToken final : public ProgressReporter {
public:
  void report(double, const std::string&) override {}
};

QString triple(const glm::dvec3& v, int decimals) {
  return QString("(%1, %2, %3)").arg(v.x, 0, 'f', decimals).arg(v.y, 0, 'f', decimals).arg(v.z, 0, 'f', decimals);
}
} // namespace

ChangeView::ChangeView(ComparisonStateModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  setMinimumSize(160, 160);
  setMouseTracking(true);
  connect(&watcher_, &QFutureWatcher<Frame>::finished, this, &ChangeView::finished);
  auto redraw = [this] { schedule(dragging_); };
  connect(&model_, &ComparisonStateModel::studyChanged, this, redraw);
  connect(&model_, &ComparisonStateModel::lensChanged, this, redraw);
  connect(&model_, &ComparisonStateModel::cameraChanged, this, redraw);
  connect(&model_, &ComparisonStateModel::changeChanged, this, [this] {
    schedule(false);
    update(); // the caption
  });
}

ChangeView::~ChangeView() {
  if (inFlight_) inFlight_->requestCancel();
  watcher_.waitForFinished();
}

QString ChangeView::caption() const {
  const ComparisonState& s = model_.state();
  return QString("%1: time point %2 (before) \u2192 time point %3 (after)")
      .arg(changeMaskName(s.changeMask))
      .arg(s.changeFrom + 1)
      .arg(s.changeTo + 1);
}

void ChangeView::show(Frame f) {
  (f.coarse ? coarseMs_ : fullMs_) = f.ms;
  last_ = std::move(f.result);
  shown_ = std::move(f.shown);
  emit frameRendered(f.ms, f.coarse);
  update();
}

void ChangeView::renderNow(bool coarse) {
  if (!model_.module().loaded()) return;
  waitForRender();
  const auto start = std::chrono::steady_clock::now();
  const int w = std::max(1, coarse ? width() / 2 : width()), h = std::max(1, coarse ? height() / 2 : height());
  Frame f;
  f.coarse = coarse;
  f.result = model_.module().changeJob(w, h).render();
  f.shown = toQImage(changeCloseupImage(f.result));
  f.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  show(std::move(f));
}

void ChangeView::cancelRender() {
  pending_ = false;
  if (inFlight_) inFlight_->requestCancel();
  watcher_.waitForFinished();
}

void ChangeView::waitForRender() { watcher_.waitForFinished(); }

void ChangeView::schedule(bool coarse) {
  if (!model_.module().loaded() || !isVisible()) return;
  if (watcher_.isRunning()) {
    pending_ = true;
    pendingCoarse_ = coarse;
    if (inFlight_) inFlight_->requestCancel();
    return;
  }
  inFlight_ = std::make_unique<CancelToken>();
  ProgressReporter* token = inFlight_.get();
  // Everything the worker reads is copied here; the first render of a selection also builds
  // its surface there, off the UI thread.
  const int w = std::max(1, coarse ? width() / 2 : width()), h = std::max(1, coarse ? height() / 2 : height());
  const TumorComparison::ChangeJob job = model_.module().changeJob(w, h);
  watcher_.setFuture(QtConcurrent::run([job, token, coarse] {
    Frame f;
    f.coarse = coarse;
    try {
      const auto start = std::chrono::steady_clock::now();
      f.result = job.render(*token);
      f.shown = toQImage(changeCloseupImage(f.result));
      f.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      f.valid = true;
    } catch (const Cancelled&) {
    } catch (const std::exception&) {
      // A selection that cannot be measured draws nothing; the caption still says which.
    }
    return f;
  }));
}

void ChangeView::finished() {
  Frame f = watcher_.result();
  const bool coarse = f.coarse;
  if (f.valid) show(std::move(f));
  if (pending_) {
    pending_ = false;
    schedule(pendingCoarse_);
  } else if (coarse && !dragging_) {
    schedule(false);
  }
}

void ChangeView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (!shown_.isNull()) painter.drawImage(rect(), shown_);
  painter.setPen(Qt::white);
  if (model_.module().loaded()) painter.drawText(QRect(6, 4, width() - 12, 36), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, caption());
  if (!hover_.isEmpty()) painter.drawText(QRect(6, height() - 40, width() - 12, 36), Qt::AlignLeft | Qt::AlignBottom | Qt::TextWordWrap, hover_);
}

void ChangeView::mousePressEvent(QMouseEvent* e) {
  if (!model_.module().loaded() || e->button() != Qt::LeftButton) return;
  dragging_ = true;
  pressed_ = e->pos();
  pressAzimuth_ = model_.state().azimuthDeg;
  pressElevation_ = model_.state().elevationDeg;
}

void ChangeView::mouseMoveEvent(QMouseEvent* e) {
  if (!model_.module().loaded()) return;
  if (dragging_) {
    model_.setOrbit(pressAzimuth_ - 0.5 * (e->x() - pressed_.x()), pressElevation_ + 0.5 * (e->y() - pressed_.y()));
    return;
  }
  const ChangeCloseupResult& r = last_;
  const int x = r.image.width ? e->x() * r.image.width / std::max(1, width()) : -1;
  const int y = r.image.height ? e->y() * r.image.height / std::max(1, height()) : -1;
  const auto at = r.at(x, y);
  if (!at) {
    hover_.clear();
  } else {
    const QString change = std::isnan(at->signedMm) ? QString("not measured (one time point has no %1)").arg(changeMaskName(model_.state().changeMask))
                           : QString("%1 %2")
                                 .arg(QString::fromStdString(signedMmText(at->signedMm)))
                                 .arg(at->signedMm > 0.05 ? "growth" : at->signedMm < -0.05 ? "shrinkage" : "no change");
    hover_ = QString("%1, direction %2\nvoxel (%3, %4, %5), LPS %6 mm")
                 .arg(change, triple(at->motion, 2))
                 .arg(at->voxel.x)
                 .arg(at->voxel.y)
                 .arg(at->voxel.z)
                 .arg(triple(at->world, 1));
    model_.setCursor(at->world);
  }
  update();
}

void ChangeView::mouseReleaseEvent(QMouseEvent* e) {
  if (!dragging_) return;
  mouseMoveEvent(e);
  dragging_ = false;
  schedule(false);
}

void ChangeView::resizeEvent(QResizeEvent*) { schedule(false); }

} // namespace tv
