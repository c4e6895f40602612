#include "ChangeView.h"

#include "Comparison/ChangeColourMap.h"
#include "ImageConversion.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace tv {

namespace {
QString triple(const glm::dvec3& v, int decimals) {
  return QString("(%1, %2, %3)").arg(v.x, 0, 'f', decimals).arg(v.y, 0, 'f', decimals).arg(v.z, 0, 'f', decimals);
}
} // namespace

ChangeView::ChangeView(ComparisonStateModel& model, QWidget* parent)
    : QWidget(parent), model_(model),
      scheduler_([this](bool coarse) { return job(coarse); }, [this](Scheduler::Scheduled&& f) { show(std::move(f)); }) {
  setMinimumSize(160, 160);
  setMouseTracking(true);
  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (!model_.affects(parts, ComparisonView::Change)) return;
    // A new selection or option is not a drag: its full frame at once.
    schedule(dragging_ && !(parts & StatePart::ChangeSelection));
    if (parts & StatePart::ChangeSelection) update(); // the caption
  });
}

ChangeView::~ChangeView() = default;

QString ChangeView::caption() const {
  const ComparisonState& s = model_.state();
  return QString("%1: time point %2 (before) \u2192 time point %3 (after)")
      .arg(changeMaskName(s.changeMask))
      .arg(s.changeFrom + 1)
      .arg(s.changeTo + 1);
}

ChangeView::Scheduler::Job ChangeView::job(bool coarse) const {
  if (!model_.module().loaded()) return {};
  // Everything the worker reads is copied here; the first render of a selection also builds
  // its surface there, off the UI thread.
  const int w = std::max(1, coarse ? width() / 2 : width()), h = std::max(1, coarse ? height() / 2 : height());
  const TumorComparison::ChangeJob change = model_.module().changeJob(w, h);
  return [change](ProgressReporter& progress) {
    // A selection that cannot be measured throws: nothing is drawn, the caption still says which.
    Frame f;
    f.result = change.render(progress);
    f.shown = toQImage(changeCloseupImage(f.result));
    return f;
  };
}

void ChangeView::show(Scheduler::Scheduled&& f) {
  (f.coarse ? coarseMs_ : fullMs_) = f.ms;
  last_ = std::move(f.frame.result);
  shown_ = std::move(f.frame.shown);
  emit frameRendered(f.ms, f.coarse);
  update();
}

void ChangeView::renderNow(bool coarse) { scheduler_.renderNow(coarse); }

void ChangeView::cancelRender() { scheduler_.cancel(); }

void ChangeView::waitForRender() { scheduler_.wait(); }

void ChangeView::schedule(bool coarse) {
  if (!model_.module().loaded() || !isVisible()) return;
  scheduler_.request(coarse);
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
  scheduler_.setDragging(true);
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
  scheduler_.setDragging(false);
  schedule(false);
}

void ChangeView::resizeEvent(QResizeEvent*) { schedule(false); }

} // namespace tv
