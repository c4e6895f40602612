#include "SliceView.h"

#include "ImageConversion.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
QString regionName(int code) {
  QStringList names;
  if (code & 1) names << "T1";
  if (code & 2) names << "T2";
  if (code & 4) names << "PET";
  return names.join('+');
}
} // namespace

SliceView::SliceView(ComparisonStateModel& model, SliceAxis axis, QWidget* parent) : QWidget(parent), model_(model), axis_(axis) {
  setMinimumSize(120, 120);
  setMouseTracking(true);
  setFocusPolicy(Qt::WheelFocus);
  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (model_.affects(parts, ComparisonView::Slices)) refresh();
  });
}

void SliceView::refresh() {
  if (!model_.module().loaded()) return;
  const SliceResult result = model_.module().renderSlice(axis_);
  grid_ = result.grid;
  annotation_ = result.annotation;
  slice_ = grid_.sliceIndex();
  image_ = toQImage(result.image);
  if (hoverAt_) updateHover(*hoverAt_);
  update();
}

QRectF SliceView::fittedRect() const {
  if (image_.isNull()) return {};
  // Square pixels: the physical aspect ratio is the image's.
  const double w = image_.width(), h = image_.height();
  const double s = std::min(width() / w, height() / h);
  return {(width() - w * s) / 2, (height() - h * s) / 2, w * s, h * s};
}

QRectF SliceView::imageRect() const {
  const QRectF fitted = fittedRect();
  if (fitted.isEmpty()) return fitted;
  // Zoomed about the widget centre, then panned.
  const QPointF c = QRectF(rect()).center();
  return {c + (fitted.topLeft() - c) * zoom_ + pan_, fitted.size() * zoom_};
}

void SliceView::setZoom(double zoom, const QPointF& anchor) {
  const QRectF fitted = fittedRect();
  const double z = std::clamp(zoom, 1.0, 16.0);
  if (fitted.isEmpty()) {
    zoom_ = z;
    return;
  }
  const QPointF topLeft = imageRect().topLeft();
  const QPointF newTopLeft = anchor - (anchor - topLeft) * (z / zoom_);
  const QPointF c = QRectF(rect()).center();
  zoom_ = z;
  pan_ = z == 1.0 ? QPointF(0, 0) : newTopLeft - c - (fitted.topLeft() - c) * z;
  if (hoverAt_) updateHover(*hoverAt_);
  update();
}

void SliceView::resetView() {
  zoom_ = 1;
  pan_ = QPointF(0, 0);
  update();
}

std::optional<glm::dvec3> SliceView::worldAt(const QPointF& p) const {
  const QRectF r = imageRect();
  if (r.isEmpty() || !r.contains(p)) return std::nullopt;
  // Pixel centres sit at half-integer image coordinates.
  const double u = (p.x() - r.left()) * image_.width() / r.width() - 0.5, v = (p.y() - r.top()) * image_.height() / r.height() - 0.5;
  return grid_.pixelToWorld(u, v);
}

QPointF SliceView::toWidget(const glm::dvec3& world) const {
  const QRectF r = imageRect();
  const glm::dvec2 uv = grid_.worldToPixel(world);
  return {r.left() + (uv.x + 0.5) * r.width() / image_.width(), r.top() + (uv.y + 0.5) * r.height() / image_.height()};
}

void SliceView::scroll(int slices) {
  if (!model_.module().loaded() || slices == 0) return;
  glm::dvec3 p = model_.module().slicePoint();
  const int a = int(axis_);
  const double last = grid_.firstSlice + (grid_.sliceCount - 1) * grid_.sliceStep;
  // Snap to the slice grid, then step; stop at the first and last slice.
  const double index = std::clamp(std::round((p[a] - grid_.firstSlice) / grid_.sliceStep) + slices, 0.0, double(grid_.sliceCount - 1));
  p[a] = std::min(grid_.firstSlice + index * grid_.sliceStep, last);
  model_.setCursor(p);
}

void SliceView::wheelEvent(QWheelEvent* event) {
  // 120 units are one notch; touchpads send fractions of it.
  wheelRemainder_ += event->angleDelta().y();
  const int notches = wheelRemainder_ / 120;
  wheelRemainder_ -= notches * 120;
  if (event->modifiers() & Qt::ControlModifier) {
    if (notches) setZoom(zoom_ * std::pow(1.25, notches), event->position());
  } else scroll(notches);
  event->accept();
}

void SliceView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_PageUp) scroll(1);
  else if (event->key() == Qt::Key_PageDown) scroll(-1);
  else if (event->key() == Qt::Key_Home) resetView();
  else QWidget::keyPressEvent(event);
}

void SliceView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton && model_.module().loaded()) {
    windowDragStart_ = event->pos();
    dragFusion_ = (event->modifiers() & Qt::ShiftModifier) && model_.state().background == SliceBackground::PetOverT1;
    const ValueWindow w = dragFusion_ ? model_.module().fusionWindow() : ValueWindow{model_.module().windowLo(), model_.module().windowHi()};
    dragLo_ = w.lo;
    dragHi_ = w.hi;
  } else if (event->button() == Qt::MiddleButton) {
    panDragStart_ = event->pos();
    panAtDragStart_ = pan_;
  } else if (event->button() == Qt::LeftButton) {
    if (auto world = worldAt(event->pos())) model_.setCursor(*world);
  }
}

void SliceView::mouseMoveEvent(QMouseEvent* event) {
  if (windowDragStart_ && (event->buttons() & Qt::RightButton)) {
    // One widget width of drag doubles (or halves) the window: relative, so it suits any unit.
    const QPoint d = event->pos() - *windowDragStart_;
    const double width = (dragHi_ - dragLo_) * std::pow(2.0, double(d.x()) / std::max(1, this->width()));
    const double level = 0.5 * (dragLo_ + dragHi_) + (dragHi_ - dragLo_) * double(d.y()) / std::max(1, height());
    if (dragFusion_) model_.setFusionWindow(level - 0.5 * width, level + 0.5 * width);
    else model_.setWindow(level - 0.5 * width, level + 0.5 * width);
  } else if (panDragStart_ && (event->buttons() & Qt::MiddleButton)) {
    pan_ = panAtDragStart_ + QPointF(event->pos() - *panDragStart_);
    update();
  } else if (event->buttons() & Qt::LeftButton) {
    if (auto world = worldAt(event->pos())) model_.setCursor(*world);
  }
  updateHover(event->pos());
}

void SliceView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton) windowDragStart_.reset();
  if (event->button() == Qt::MiddleButton) panDragStart_.reset();
}

void SliceView::leaveEvent(QEvent*) {
  hoverAt_.reset();
  hover_.clear();
  update();
}

void SliceView::updateHover(const QPointF& position) {
  hoverAt_ = position;
  const auto world = worldAt(position);
  QString text;
  if (world && model_.module().loaded()) {
    const TumorComparison::PointValue v = model_.module().valueAt(*world);
    auto coordinate = [](double x, char positive, char negative) {
      return QString("%1 %2").arg(x >= 0 ? positive : negative).arg(std::abs(x), 0, 'f', 1);
    };
    QStringList values;
    for (const TumorComparison::SeriesValue& s : v.series)
      values << QString::fromStdString(s.name) + " " +
                    (!std::isfinite(s.value) ? QString("outside")
                     : s.unit == "SUV"       ? QString::number(double(s.value), 'f', 2) + " SUV"
                                             : QString::number(double(s.value), 'g', 6) + (s.unit.empty() ? "" : " " + QString::fromStdString(s.unit)));
    text = coordinate(world->x, 'L', 'R') + " " + coordinate(world->y, 'P', 'A') + " " + coordinate(world->z, 'S', 'I') + " mm: " +
           values.join("  ") + (v.code ? "  in " + regionName(v.code) : QString());
  }
  if (text != hover_) {
    hover_ = text;
    update();
  }
}

void SliceView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) return;
  const QRectF target = imageRect();
  painter.drawImage(target, image_);
  // Zoomed in, the letters and the scale bar stay at the widget's edges.
  // The annotations in Qt text rather than burnt into the image (as the CLI's PNGs have
  // them): sharp at any widget size. The content is Logic's (annotateSlice).
  painter.setPen(Qt::white);
  const QFontMetrics metrics = painter.fontMetrics();
  const int margin = 4, line = metrics.height();
  const QRectF area = target.intersected(QRectF(rect()));
  auto letter = [&](char c, Qt::Alignment where) { painter.drawText(area.adjusted(margin, margin, -margin, -margin), where, QString(c)); };
  painter.setFont([&] {
    QFont f = painter.font();
    f.setBold(true);
    return f;
  }());
  letter(annotation_.left, Qt::AlignLeft | Qt::AlignVCenter);
  letter(annotation_.right, Qt::AlignRight | Qt::AlignVCenter);
  letter(annotation_.top, Qt::AlignHCenter | Qt::AlignTop);
  letter(annotation_.bottom, Qt::AlignHCenter | Qt::AlignBottom);
  painter.setFont(font());
  painter.drawText(QPointF(margin, margin + line), QString::fromStdString(annotation_.position).replace("MM", "mm"));
  painter.drawText(QPointF(margin, margin + 2 * line), QString("slice %1").arg(QString::fromStdString(annotation_.slice)));
  // Scale bar, bottom-left of the visible image, in widget pixels; halved while zoomed in
  // past 40 % of the visible width.
  double bar = annotation_.scaleBarPixels * target.width() / image_.width(), barMm = annotation_.scaleBarMm;
  while (bar > 0.4 * area.width() && barMm > 1) bar /= 2, barMm /= 2;
  const QPointF start(area.left() + margin, area.bottom() - margin - 2);
  painter.fillRect(QRectF(start, QSizeF(bar, 3)), Qt::white);
  painter.drawText(QPointF(start.x(), start.y() - 4), QString("%1 mm").arg(barMm));
  if (!hover_.isEmpty()) painter.drawText(QRectF(rect()).adjusted(margin, margin, -margin, -margin - line - 6), Qt::AlignRight | Qt::AlignBottom, hover_);
}

} // namespace tv
