#include "RingDiagramWidget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
constexpr int kBarHeight = 60;
QColor colourOf(int mask, bool selected) {
  const glm::vec3 c = mask == 7 ? glm::vec3(1.f) : overlapColour(mask);
  QColor q = QColor::fromRgbF(c.r, c.g, c.b);
  return selected ? q : q.darker(300);
}
} // namespace

RingDiagramWidget::RingDiagramWidget(ComparisonStateModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  setMouseTracking(true);
  setMinimumSize(180, 220);
  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (!model_.affects(parts, ComparisonView::Ring)) return;
    if (model_.module().loaded()) inLens_ = model_.module().regionsInLens();
    update();
  });
}

// Room around the ring for the labels (text at 1.14 ring radii, up to ~80 px wide).
double RingDiagramWidget::scale() const { return std::max(1.0, (0.5 * std::min(width() - 190, height() - kBarHeight - 40)) / 1.05); }
QPointF RingDiagramWidget::centre() const { return QPointF(0.5 * width(), 0.5 * (height() - kBarHeight)); }
QPointF RingDiagramWidget::toWidget(double x, double y) const { return centre() + QPointF(x, -y) * scale(); }

int RingDiagramWidget::codeAt(const QPointF& p) const {
  if (!model_.module().loaded() || scale() <= 0) return 0;
  const QPointF d = (p - centre()) / scale();
  return model_.module().ring().codeAt(d.x(), -d.y()).value_or(0);
}

void RingDiagramWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(32, 32, 32));
  if (!model_.module().loaded()) return;
  const RingDiagram ring = model_.module().ring();
  const ComparisonState& state = model_.state();
  const double s = scale();
  for (const RingBand& b : ring.bands) {
    QPainterPath path;
    const double start = b.startRad * 180 / M_PI, sweep = (b.endRad - b.startRad) * 180 / M_PI;
    const QPointF c = centre();
    const QRectF outer(c.x() - b.outerRadius * s, c.y() - b.outerRadius * s, 2 * b.outerRadius * s, 2 * b.outerRadius * s);
    const QRectF inner(c.x() - b.innerRadius * s, c.y() - b.innerRadius * s, 2 * b.innerRadius * s, 2 * b.innerRadius * s);
    path.arcMoveTo(outer, start);
    path.arcTo(outer, start, sweep);
    if (b.innerRadius > 0) path.arcTo(inner, start + sweep, -sweep);
    else path.lineTo(c);
    path.closeSubpath();
    const bool selected = state.overlapMode ? state.selected[std::size_t(b.code)] : (state.shownMasks() & b.code) != 0;
    painter.fillPath(path, colourOf(b.mask, selected));
    const bool outlined = state.overlapMode && inLens_[std::size_t(b.code)];
    painter.strokePath(path, QPen(outlined ? Qt::white : QColor(32, 32, 32), outlined ? 2.0 : 1.0));
  }
  // Stippled borders between segments of one mask (thesis figure 7.5): the solid outline
  // there is painted over in the mask's colour, then dashed.
  for (const RingSeparator& sep : ring.separators) {
    const QPointF a = toWidget(sep.innerRadius * std::cos(sep.angleRad), sep.innerRadius * std::sin(sep.angleRad));
    const QPointF b = toWidget(sep.outerRadius * std::cos(sep.angleRad), sep.outerRadius * std::sin(sep.angleRad));
    painter.setPen(QPen(colourOf(sep.mask, true), 2.0));
    painter.drawLine(a, b);
    painter.setPen(QPen(QColor(32, 32, 32), 1.0, Qt::DashLine));
    painter.drawLine(a, b);
  }
  // Labels, always visible: outside the ring on each segment's mid-angle with a leader line;
  // the disc's in its centre.
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.5));
  painter.setFont(small);
  const QFontMetrics metrics(small);
  struct Placed {
    QRectF rect;
    QPointF edge; ///< where the leader line leaves the ring
    QString text;
  };
  std::vector<Placed> placed;
  for (const RingLabel& label : ring.labels) {
    const QString text = QString::fromStdString(label.text);
    const QPointF at = toWidget(label.textX, label.textY);
    const QSizeF size(metrics.horizontalAdvance(text) + 2, metrics.height());
    if (label.code == 7 && label.textX == 0 && label.textY == 0) {
      // In the disc when it fits, else in the top-left corner, outside the ring.
      const double disc = ring.bands.empty() ? 0 : 2 * ring.bands.front().outerRadius * scale();
      if (size.width() + 4 <= disc) {
        painter.setPen(Qt::black);
        painter.drawText(QRectF(at - QPointF(0.5 * size.width(), 0.5 * size.height()), size), Qt::AlignCenter, text);
      } else {
        painter.setPen(Qt::white);
        painter.drawText(QPointF(4, metrics.ascent() + 2), "centre: " + text);
      }
      continue;
    }
    const double length = std::max(std::hypot(label.textX, label.textY), 1e-9);
    // Left of the centre the text ends at its anchor, right of it it starts there.
    double x = label.textX < -0.2 * ring.radius ? at.x() - size.width() : label.textX > 0.2 * ring.radius ? at.x() : at.x() - 0.5 * size.width();
    x = std::clamp(x, 1.0, std::max(1.0, width() - size.width() - 1)); // kept inside the widget
    placed.push_back({QRectF(QPointF(x, at.y() - 0.5 * size.height()), size),
                      toWidget(label.textX * ring.radius * 1.01 / length, label.textY * ring.radius * 1.01 / length), text});
  }
  // Small neighbouring segments would stack their texts: from the top down, a text that
  // overlaps one already placed moves just below it (its leader line still points at its
  // segment).
  std::sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.rect.center().y() < b.rect.center().y(); });
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (bool moved = true; moved;) {
      moved = false;
      for (std::size_t j = 0; j < i; ++j)
        if (placed[i].rect.intersects(placed[j].rect)) {
          placed[i].rect.moveTop(placed[j].rect.bottom() + 1);
          moved = true;
        }
    }
  for (const Placed& p : placed) {
    const QPointF end(p.edge.x() < p.rect.left() ? p.rect.left() : p.edge.x() > p.rect.right() ? p.rect.right() : p.rect.center().x(),
                      p.rect.center().y());
    painter.setPen(QPen(QColor(200, 200, 200), 1.0));
    painter.drawLine(p.edge, end);
    painter.setPen(Qt::white);
    painter.drawText(p.rect, Qt::AlignCenter, p.text);
  }
  painter.setFont(font());
  // The bar of mask sizes beneath, in mL.
  const TimePointOverlap& stats = model_.module().statistics().timePoints[std::size_t(state.timePoint)];
  double largest = 0;
  for (const RegionSize& m : stats.masks) largest = std::max(largest, m.ml);
  const char* names[3] = {"T1", "T2", "PET"};
  for (int m = 0; m < 3; ++m) {
    const int y = height() - kBarHeight + 4 + m * 18;
    const double w = largest > 0 ? (width() - 125) * stats.masks[std::size_t(m)].ml / largest : 0;
    painter.fillRect(QRectF(40, y, w, 14), colourOf(1 << m, true));
    painter.setPen(Qt::white);
    painter.drawText(QPointF(4, y + 12), names[m]);
    painter.drawText(QPointF(44 + w, y + 12), QString::number(stats.masks[std::size_t(m)].ml, 'f', 1) + " mL");
  }
}

void RingDiagramWidget::mousePressEvent(QMouseEvent* e) {
  const int code = codeAt(e->pos());
  if (!code) return;
  model_.toggleSegment(code); // a region, or in mask mode every region of the mask
}

void RingDiagramWidget::mouseMoveEvent(QMouseEvent* e) {
  const int code = codeAt(e->pos());
  if (!code) {
    hoverText_.clear();
    QToolTip::hideText();
    return;
  }
  const TimePointOverlap& stats = model_.module().statistics().timePoints[std::size_t(model_.state().timePoint)];
  const RegionSize size = model_.state().overlapMode ? stats.regions[std::size_t(code)] : stats.masks[std::size_t(code == 1 ? 0 : code == 2 ? 1 : 2)];
  hoverText_ = QString("%1: %2 mL, %3 voxels")
                   .arg(model_.state().overlapMode ? overlapRegionName(code) : overlapRegionName(code))
                   .arg(size.ml, 0, 'f', 2)
                   .arg(size.voxels);
  QToolTip::showText(e->globalPos(), hoverText_, this);
}

} // namespace tv
