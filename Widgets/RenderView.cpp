#include "RenderView.h"

#include "ImageConversion.h"

#include <QMouseEvent>
#include <QPainter>
#include <QtConcurrent>

#include <chrono>
#include <cmath>

namespace tv {

namespace {
/// Cancels a render whose result nobody wants any more.
class CancelToken final : public ProgressReporter {
public:
  void report(double, const std::string&) override {}
};
constexpr double kCoarseStepMm = 2.0;
} // namespace

RenderView::RenderView(ComparisonStateModel& model, Kind kind, QWidget* parent) : QWidget(parent), model_(model), kind_(kind) {
  setMinimumSize(160, 160);
  setMouseTracking(true);
  connect(&watcher_, &QFutureWatcher<Frame>::finished, this, &RenderView::finished);
  auto full = [this] { schedule(drag_ != Drag::None); };
  connect(&model_, &ComparisonStateModel::studyChanged, this, full);
  connect(&model_, &ComparisonStateModel::lensChanged, this, full);
  connect(&model_, &ComparisonStateModel::cameraChanged, this, full);
  if (kind_ == Kind::Context) connect(&model_, &ComparisonStateModel::contextChanged, this, full);
  if (kind_ == Kind::Closeup) {
    connect(&model_, &ComparisonStateModel::selectionChanged, this, full);
    connect(&model_, &ComparisonStateModel::planeChanged, this, full);
    // The axial plane follows the cursor: only then does the cursor change the closeup.
    connect(&model_, &ComparisonStateModel::cursorChanged, this, [this] {
      if (model_.state().showAxialPlane) schedule(true);
    });
    // The plane is drawn in the 2D views' window.
    connect(&model_, &ComparisonStateModel::windowChanged, this, [this] {
      if (model_.state().showAxialPlane) schedule(true);
    });
  }
}

RenderView::~RenderView() {
  if (inFlight_) inFlight_->requestCancel();
  watcher_.waitForFinished();
}

std::function<RenderView::Frame(ProgressReporter&)> RenderView::job(bool coarse) const {
  // Everything the render reads is copied here, on the UI thread; the worker sees no state.
  const int w = std::max(1, coarse ? width() / 2 : width()), h = std::max(1, coarse ? height() / 2 : height());
  TumorComparison& module = model_.module();
  const double step = coarse ? kCoarseStepMm : 0;
  auto timed = [coarse](auto&& draw) {
    const auto start = std::chrono::steady_clock::now();
    Frame f;
    f.coarse = coarse;
    f.image = draw();
    f.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return f;
  };
  if (kind_ == Kind::Context) {
    const ContextViewRequest r = module.contextViewRequest(w, h, step);
    EffectGraph* graph = &module.graph();
    const glm::dvec3 centre = module.state().lensCentre;
    const double radius = module.state().lensRadiusMm;
    return [=](ProgressReporter& progress) {
      return timed([&] {
        RenderResult image = renderContextView(r, *graph, progress);
        drawLensRing(image, r.camera, centre, radius);
        return image;
      });
    };
  }
  const CloseupRequest r = module.closeupRequest(w, h, step);
  return [=](ProgressReporter& progress) {
    return timed([&] {
      RenderResult image = renderCloseup(r, progress).image;
      drawLensRing(image, r.camera, r.lensCentre, r.lensRadiusMm);
      return image;
    });
  };
}

void RenderView::renderNow(bool coarse) {
  if (!model_.module().loaded()) return;
  waitForRender();
  CancelToken token;
  Frame f = job(coarse)(token);
  (coarse ? coarseMs_ : fullMs_) = f.ms;
  last_ = std::move(f.image);
  shown_ = toQImage(last_);
  update();
}

void RenderView::cancelRender() {
  pending_ = false;
  if (inFlight_) inFlight_->requestCancel();
  watcher_.waitForFinished();
}

void RenderView::waitForRender() {
  watcher_.waitForFinished();
}

void RenderView::schedule(bool coarse) {
  if (!model_.module().loaded() || !isVisible()) return;
  if (watcher_.isRunning()) {
    // One render at a time (the context view's caches are not shared between threads):
    // the one in flight is cancelled and this one starts when it ends.
    pending_ = true;
    pendingCoarse_ = coarse;
    if (inFlight_) inFlight_->requestCancel();
    return;
  }
  inFlight_ = std::make_unique<CancelToken>();
  ProgressReporter* token = inFlight_.get();
  auto work = job(coarse);
  watcher_.setFuture(QtConcurrent::run([work, token] {
    try {
      return work(*token);
    } catch (const Cancelled&) {
      return Frame{};
    }
  }));
}

void RenderView::finished() {
  Frame f = watcher_.result();
  if (f.image.width > 0) {
    (f.coarse ? coarseMs_ : fullMs_) = f.ms;
    last_ = std::move(f.image);
    shown_ = toQImage(last_);
    emit frameRendered(f.ms, f.coarse);
    update();
  }
  if (pending_) {
    pending_ = false;
    schedule(pendingCoarse_);
  } else if (f.coarse && drag_ == Drag::None) {
    schedule(false); // idle again: the full frame
  }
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
  TumorComparison& module = model_.module();
  const Camera camera = kind_ == Kind::Context ? module.contextCamera() : module.closeupCamera();
  return projectedSphere(camera, width(), height(), module.state().lensCentre, module.state().lensRadiusMm);
}

void RenderView::paintEvent(QPaintEvent*) {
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
  if (wasDragging) schedule(false); // idle: the full frame
}

void RenderView::resizeEvent(QResizeEvent*) {
  schedule(false);
}

} // namespace tv
