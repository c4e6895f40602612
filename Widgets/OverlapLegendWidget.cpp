#include "OverlapLegendWidget.h"

#include "Comparison/OverlapTable.h"

#include <QPainter>

#include <algorithm>

namespace tv {

namespace {
constexpr int kSwatch = 12;
struct Entry {
  QString text;
  QColor colour;
  bool ring = false;
};
QVector<Entry> legend() {
  QVector<Entry> entries;
  for (int code : {1, 2, 4, 3, 5, 6, 7}) {
    const glm::vec3 c = overlapColour(code);
    entries.push_back({QString("%1 %2").arg(overlapRegionName(code), overlapColourName(code)), QColor::fromRgbF(c.r, c.g, c.b)});
  }
  entries.push_back({"lens ring", Qt::red, true});
  entries.push_back({"outside the lens", QColor::fromRgbF(0.55, 0.55, 0.55)});
  return entries;
}
} // namespace

OverlapLegendWidget::OverlapLegendWidget(QWidget* parent) : QWidget(parent) {}

int OverlapLegendWidget::rowHeight() const { return std::max(kSwatch + 2, fontMetrics().height() + 2); }

QStringList OverlapLegendWidget::entries() {
  QStringList texts;
  for (const Entry& e : legend()) texts << e.text;
  return texts;
}

QSize OverlapLegendWidget::sizeHint() const {
  // Two columns of entries.
  const int rows = (legend().size() + 1) / 2;
  return {260, rows * rowHeight() + 4};
}

void OverlapLegendWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QVector<Entry> entries = legend();
  const int rows = (entries.size() + 1) / 2, columnWidth = width() / 2, kRowHeight = rowHeight();
  for (int i = 0; i < entries.size(); ++i) {
    const int x = (i / rows) * columnWidth + 2, y = (i % rows) * kRowHeight + 2;
    const QRect box(x, y + 1, kSwatch, kSwatch);
    if (entries[i].ring) {
      painter.setPen(QPen(entries[i].colour, 2));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(box.adjusted(1, 1, -1, -1));
    } else {
      painter.fillRect(box, entries[i].colour);
    }
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(x + kSwatch + 4, y, columnWidth - kSwatch - 6, kRowHeight), Qt::AlignLeft | Qt::AlignVCenter, entries[i].text);
  }
}

} // namespace tv
