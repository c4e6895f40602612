#include "RenderView.h"

#include "ImageConversion.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace tv {

namespace {
constexpr double kCoarseStepMm = 2.0;
} // namespace

RenderView::RenderView(ComparisonStateModel& model, Kind kind, QWidget* parent)
    : QWidget(parent), model_(model), kind_(kind),
      scheduler_([this](bool coarse) { return job(coarse); }, [this](Scheduler::Scheduled&& f) { show(std::move(f)); }) {
  setMinimumSize(160, 160);
  setMouseTracking(true);
  const ComparisonView view = kind_ == Kind::Context ? ComparisonView::Context : ComparisonView::Closeup;
  connect(&model_, &ComparisonStateModel::changed, this, [this, view](unsigned parts) {
    if (parts & StatePart::Lens) {
      ringStale_ = true; // drawn over the last frame: no render for the ring
      update();
    }
    // A state change while dragging is part of the drag: coarse. The closeup's plane follows
    // the cursor, also on hover: coarse too.
    if (model_.affects(parts, view)) schedule(drag_ != Drag::None || !(parts & ~(StatePart::Cursor | StatePart::SliceDisplay)));
  });
}

RenderView::~RenderView() = default;

RenderView::Scheduler::Job RenderView::job(bool coarse) {
  if (!model_.module().loaded()) return {};
  // The request is a copy made here, on the UI thread; the worker reads only it and the
  // volumes (and, for the context view, its caches) it points to, which stay until the
  // panel cancels the render before loading another study.
  const int w = std::max(1, coarse ? width() / 2 : width()), h = std::max(1, coarse ? height() / 2 : height());
  const TumorComparison& module = model_.module();
  const double step = coarse ? kCoarseStepMm : 0;
  if (kind_ == Kind::Context) {
    const ContextViewRequest r = module.contextViewRequest(w, h, step);
    EffectGraph* graph = &model_.contextGraph();
    return [r, graph](ProgressReporter& progress) { return Frame{renderContextView(r, *graph, progress), r.camera}; };
  }
  const CloseupRequest r = module.closeupRequest(w, h, step);
  return [r](ProgressReporter& progress) { return Frame{renderCloseup(r, progress).image, r.camera}; };
}

void RenderView::show(Scheduler::Scheduled&& f) {
  (f.coarse ? coarseMs_ : fullMs_) = f.ms;
  last_ = std::move(f.frame.image);
  lastCamera_ = f.frame.camera;
  frame_ = toQImage(last_);
  ringStale_ = true;
  emit frameRendered(f.ms, f.coarse);
  update();
}

void RenderView::renderNow(bool coarse) { scheduler_.renderNow(coarse); }

void RenderView::cancelRender() { scheduler_.cancel(); }

void RenderView::waitForRender() { scheduler_.wait(); }

void RenderView::schedule(bool coarse) {
  if (!model_.module().loaded() || !isVisible()) return;
  scheduler_.request(coarse);
}

QPoint RenderView::toImage(const QPoint& p) const {
  if (last_.width == 0) return QPoint(-1, -1);
  return QPoint(p.x() * last_.width / std::max(1, width()), p.y() * last_.height / std::max(1, height()));
}

std::optional<glm::dvec3> RenderView::hitAt(const QPoint& position) const {
  const QPoint p = toImage(position);
  if (p.x() < 0 || p.y() < 0 || p.x() >= last_.width || p.y() >= last_.height) return std::nullopt;
  const std::size_t n = last_.index(p.x(), p.y());
  if (!std::isfinite(last_.depth[n])) return std::nullopt;
  return glm::dvec3(last_.firstHit[n]);
}

glm::dvec3 RenderView::lensRing() const {
  const TumorComparison& module = model_.module();
  const Camera camera = kind_ == Kind::Context ? module.contextCamera() : module.closeupCamera();
  return projectedSphere(camera, width(), height(), module.state().lensCentre, module.state().lensRadiusMm);
}

void RenderView::paintEvent(QPaintEvent*) {
  if (ringStale_ && !frame_.isNull()) {
    // The ring of the current lens over the last frame, with that frame's camera, drawn as
    // the renders burn it in (drawLensRing) at the frame's resolution.
    RenderResult ring;
    ring.width = frame_.width();
    ring.height = frame_.height();
    ring.color.assign(std::size_t(ring.width) * std::size_t(ring.height), glm::vec4(0.f));
    drawLensRing(ring, lastCamera_, model_.state().lensCentre, model_.state().lensRadiusMm);
    shown_ = frame_.copy();
    for (int y = 0; y < ring.height; ++y)
      for (int x = 0; x < ring.width; ++x)
        if (ring.color[ring.index(x, y)].a > 0.f) shown_.setPixel(x, y, qRgb(255, 0, 0));
    ringStale_ = false;
  }
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (!shown_.isNull()) painter.drawImage(rect(), shown_);
  if (rulerStart_ && rulerEnd_ && rulerMm_) {
    painter.setPen(QPen(Qt::yellow, 2));
    painter.drawLine(pressed_, rulerAt_);
    painter.drawText(rulerAt_ + QPoint(8, -8), QString::number(*rulerMm_, 'f', 1) + " mm");
  }
}

void RenderView::mousePressEvent(QMouseEvent* e) {
  if (!model_.module().loaded()) return;
  pressed_ = e->pos();
  pressAzimuth_ = model_.state().azimuthDeg;
  pressElevation_ = model_.state().elevationDeg;
  pressRadius_ = model_.state().lensRadiusMm;
  if (e->button() == Qt::RightButton) {
    drag_ = Drag::Ruler;
    rulerStart_ = hitAt(e->pos());
    rulerEnd_.reset();
    rulerMm_.reset();
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const glm::dvec3 ring = lensRing();
  if (e->modifiers() & Qt::ShiftModifier) drag_ = Drag::Centre;
  else if (ring.z > 0 && std::abs(std::hypot(e->x() - ring.x, e->y() - ring.y) - ring.z) <= 6.0) drag_ = Drag::Radius;
  else drag_ = Drag::Orbit;
  scheduler_.setDragging(true);
}

void RenderView::mouseMoveEvent(QMouseEvent* e) {
  if (!model_.module().loaded()) return;
  switch (drag_) {
  case Drag::None:
    if (auto hit = hitAt(e->pos())) model_.setCursor(*hit);
    break;
  case Drag::Orbit:
    model_.setOrbit(pressAzimuth_ - 0.5 * (e->x() - pressed_.x()), pressElevation_ + 0.5 * (e->y() - pressed_.y()));
    break;
  case Drag::Radius: {
    const glm::dvec3 ring = lensRing();
    const double pressedDistance = std::hypot(pressed_.x() - ring.x, pressed_.y() - ring.y);
    const double distance = std::hypot(e->x() - ring.x, e->y() - ring.y);
    if (pressedDistance > 1) model_.setLens(model_.state().lensCentre, pressRadius_ * distance / pressedDistance);
    break;
  }
  case Drag::Centre:
    if (auto hit = hitAt(e->pos())) model_.setLens(*hit, model_.state().lensRadiusMm);
    break;
  case Drag::Ruler:
    rulerEnd_ = hitAt(e->pos());
    rulerAt_ = e->pos();
    rulerMm_ = rulerStart_ && rulerEnd_ ? std::optional<double>(glm::length(*rulerEnd_ - *rulerStart_)) : std::nullopt;
    update();
    break;
  }
}

void RenderView::mouseReleaseEvent(QMouseEvent* e) {
  const bool wasDragging = drag_ == Drag::Orbit || drag_ == Drag::Radius || drag_ == Drag::Centre;
  if (drag_ != Drag::None) mouseMoveEvent(e);
  drag_ = Drag::None;
  scheduler_.setDragging(false);
  if (wasDragging) schedule(false); // idle: the full frame
}

void RenderView::resizeEvent(QResizeEvent*) {
  schedule(false);
}

} // namespace tv
