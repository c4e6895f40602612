#include "OverlapTableWidget.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QPixmap>
#include <QSignalBlocker>
#include <QSlider>

namespace tv {

namespace {
constexpr int kSliderSteps = 100;

QPixmap swatch(const glm::vec3& c) {
  QPixmap p(14, 14);
  p.fill(QColor::fromRgbF(c.r, c.g, c.b));
  return p;
}
} // namespace

OverlapTableWidget::OverlapTableWidget(ComparisonStateModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  QFont small = font(); // seven rows of five columns in the side panel
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.0));
  setFont(small);
  grid_ = new QGridLayout(this);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setHorizontalSpacing(4);
  grid_->setVerticalSpacing(1);
  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (!model_.affects(parts, ComparisonView::Table)) return;
    // New rows (a study, a time point's sizes, masks or regions), or the same rows' values.
    if (parts & (StatePart::Study | StatePart::TimePoint | StatePart::Mode)) rebuild();
    else sync();
  });
  rebuild();
}

void OverlapTableWidget::rebuild() {
  while (QLayoutItem* item = grid_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  checks_ = {};
  sliders_ = {};
  rows_ = 0;
  if (!model_.module().loaded()) return;
  const bool overlapMode = model_.state().overlapMode;
  int column = 0;
  for (const char* heading : {"", overlapMode ? "region" : "mask", "mL, voxels", "shown", "opacity"}) {
    auto* label = new QLabel(QString("<b>%1</b>").arg(heading));
    grid_->addWidget(label, 0, column++);
  }
  for (const OverlapTableRow& row : model_.module().overlapTable()) {
    const int r = ++rows_;
    const int code = row.code;
    auto* colour = new QLabel;
    colour->setPixmap(swatch(row.colour));
    colour->setToolTip(QString::fromStdString(row.colourName));
    grid_->addWidget(colour, r, 0);
    grid_->addWidget(new QLabel(QString::fromStdString(row.name)), r, 1); // the colour's name: in the legend
    grid_->addWidget(new QLabel(QString("%1, %2").arg(row.size.ml, 0, 'f', 1).arg(row.size.voxels)), r, 2);
    auto* check = new QCheckBox;
    check->setToolTip("drawn inside the lens and in the ellipsoid diagram");
    connect(check, &QCheckBox::toggled, this, [this, code](bool on) { model_.setRowVisible(code, on); });
    grid_->addWidget(check, r, 3);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(0, kSliderSteps);
    slider->setMinimumWidth(40);
    slider->setToolTip(code == 1 || code == 2 || code == 4 ? "opacity inside the lens; also of this mask's ellipsoids"
                                                           : "opacity inside the lens");
    connect(slider, &QSlider::valueChanged, this, [this, code](int v) { model_.setOpacity(code, double(v) / kSliderSteps); });
    grid_->addWidget(slider, r, 4);
    checks_[std::size_t(code)] = check;
    sliders_[std::size_t(code)] = slider;
  }
  grid_->setColumnStretch(4, 1);
  sync();
}

void OverlapTableWidget::sync() {
  if (!model_.module().loaded()) return;
  for (const OverlapTableRow& row : model_.module().overlapTable()) {
    if (QCheckBox* check = checks_[std::size_t(row.code)]) {
      const QSignalBlocker block(check);
      check->setChecked(row.visible);
    }
    if (QSlider* slider = sliders_[std::size_t(row.code)]) {
      const QSignalBlocker block(slider);
      slider->setValue(int(std::lround(row.opacity * kSliderSteps)));
    }
  }
}

} // namespace tv
