#include "TransferFunctionEditor.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"

#include <QColorDialog>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace tv {

namespace {
constexpr double kPickRadius = 7; ///< widget pixels around a point that grab it
constexpr int kBins = 128;
} // namespace

/// The painted area of the editor: histogram, curve, colour bar; all mouse editing.
class TransferFunctionCanvas : public QWidget {
public:
  explicit TransferFunctionCanvas(TransferFunctionEditor& editor) : editor_(editor) {
    setMinimumSize(200, 110);
    setMouseTracking(false);
  }

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent*) override { dragOpacity_ = dragColor_ = -1; }
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  int opacityPointAt(const QPointF& p) const {
    const auto& points = editor_.tf_.opacity;
    for (int i = 0; i < int(points.size()); ++i)
      if (QLineF(p, editor_.opacityPointPosition(i)).length() <= kPickRadius) return i;
    return -1;
  }
  int colorPointAt(const QPointF& p) const {
    const auto& points = editor_.tf_.color;
    for (int i = 0; i < int(points.size()); ++i)
      if (std::abs(p.x() - editor_.colorPointPosition(i).x()) <= kPickRadius && editor_.colorBarRect().adjusted(0, -4, 0, 4).contains(p)) return i;
    return -1;
  }
  /// x of a point kept strictly between its neighbours (the JSON needs increasing x).
  template <typename Points>
  double clampedX(const Points& points, int i, double x) const {
    const double gap = (editor_.hi_ - editor_.lo_) * 1e-4;
    const double lo = i > 0 ? points[std::size_t(i - 1)].x + gap : editor_.lo_;
    const double hi = i + 1 < int(points.size()) ? points[std::size_t(i + 1)].x - gap : editor_.hi_;
    return std::clamp(x, lo, std::max(lo, hi));
  }
  TransferFunctionEditor& editor_;
  int dragOpacity_ = -1, dragColor_ = -1;
};

void TransferFunctionCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(30, 30, 30));
  const QRectF curve = editor_.curveRect(), bar = editor_.colorBarRect();
  // Histogram, log counts.
  const auto& h = editor_.histogram_;
  const double top = h.empty() ? 0 : std::log1p(*std::max_element(h.begin(), h.end()));
  if (top > 0)
    for (std::size_t b = 0; b < h.size(); ++b) {
      const double x0 = curve.left() + curve.width() * double(b) / double(h.size()), w = curve.width() / double(h.size());
      const double height = curve.height() * std::log1p(h[b]) / top;
      painter.fillRect(QRectF(x0, curve.bottom() - height, w + 0.5, height), QColor(85, 85, 85));
    }
  // Colour bar: the TF's colour at each pixel column.
  for (int x = int(bar.left()); x < int(bar.right()); ++x) {
    const glm::dvec3 c = editor_.tf_.colorAt(editor_.valueAtX(x + 0.5));
    painter.fillRect(QRectF(x, bar.top(), 1, bar.height()), QColor::fromRgbF(c.r, c.g, c.b));
  }
  for (int i = 0; i < int(editor_.tf_.color.size()); ++i) {
    const QPointF p = editor_.colorPointPosition(i);
    QPolygonF marker;
    marker << QPointF(p.x(), bar.top()) << QPointF(p.x() - 5, bar.top() - 7) << QPointF(p.x() + 5, bar.top() - 7);
    painter.setPen(Qt::black);
    painter.setBrush(Qt::white);
    painter.drawPolygon(marker);
  }
  // Opacity curve and its points.
  QPainterPath path;
  for (int i = 0; i < int(editor_.tf_.opacity.size()); ++i) {
    const QPointF p = editor_.opacityPointPosition(i);
    if (i == 0) path.moveTo(QPointF(curve.left(), p.y())), path.lineTo(p);
    else path.lineTo(p);
  }
  if (!editor_.tf_.opacity.empty()) path.lineTo(QPointF(curve.right(), editor_.opacityPointPosition(int(editor_.tf_.opacity.size()) - 1).y()));
  painter.setPen(QPen(QColor(255, 210, 80), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(path);
  for (int i = 0; i < int(editor_.tf_.opacity.size()); ++i) {
    const glm::dvec3 c = editor_.tf_.colorAt(editor_.tf_.opacity[std::size_t(i)].x);
    painter.setPen(QPen(Qt::white, 1));
    painter.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
    painter.drawEllipse(editor_.opacityPointPosition(i), 4, 4);
  }
  painter.setPen(Qt::lightGray);
  painter.drawText(curve.adjusted(3, 2, -3, 0), Qt::AlignLeft | Qt::AlignTop, QString::number(editor_.lo_, 'g', 4));
  painter.drawText(curve.adjusted(3, 2, -3, 0), Qt::AlignRight | Qt::AlignTop, QString::number(editor_.hi_, 'g', 4));
}

void TransferFunctionCanvas::mousePressEvent(QMouseEvent* event) {
  auto& tf = editor_.tf_;
  const QPointF p = event->pos();
  if (event->button() == Qt::LeftButton) {
    dragOpacity_ = opacityPointAt(p);
    dragColor_ = dragOpacity_ < 0 ? colorPointAt(p) : -1;
  } else if (event->button() == Qt::RightButton) {
    if (const int i = opacityPointAt(p); i >= 0 && tf.opacity.size() > 1) {
      tf.opacity.erase(tf.opacity.begin() + i);
      editor_.edited();
    } else if (const int c = colorPointAt(p); c >= 0) {
      tf.color.erase(tf.color.begin() + c);
      editor_.edited();
    }
  }
}

void TransferFunctionCanvas::mouseMoveEvent(QMouseEvent* event) {
  auto& tf = editor_.tf_;
  const QPointF p = event->pos();
  if (dragOpacity_ >= 0) {
    auto& point = tf.opacity[std::size_t(dragOpacity_)];
    point.x = clampedX(tf.opacity, dragOpacity_, editor_.valueAtX(p.x()));
    point.alpha = editor_.alphaAtY(p.y());
    editor_.edited();
  } else if (dragColor_ >= 0) {
    tf.color[std::size_t(dragColor_)].x = clampedX(tf.color, dragColor_, editor_.valueAtX(p.x()));
    editor_.edited();
  }
}

void TransferFunctionCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  auto& tf = editor_.tf_;
  const QPointF p = event->pos();
  const double x = editor_.valueAtX(p.x());
  if (editor_.colorBarRect().adjusted(0, -8, 0, 4).contains(p)) {
    if (const int c = colorPointAt(p); c >= 0) {
      const glm::dvec3 old = tf.color[std::size_t(c)].rgb;
      const QColor picked = QColorDialog::getColor(QColor::fromRgbF(old.r, old.g, old.b), this, "Colour point");
      if (picked.isValid()) tf.color[std::size_t(c)].rgb = glm::dvec3(picked.redF(), picked.greenF(), picked.blueF());
    } else {
      const auto at = std::upper_bound(tf.color.begin(), tf.color.end(), x, [](double v, const auto& q) { return v < q.x; });
      if ((at == tf.color.end() || at->x > x) && (at == tf.color.begin() || (at - 1)->x < x)) tf.color.insert(at, {x, tf.colorAt(x)});
    }
    editor_.edited();
  } else if (editor_.curveRect().contains(p) && opacityPointAt(p) < 0) {
    const auto at = std::upper_bound(tf.opacity.begin(), tf.opacity.end(), x, [](double v, const auto& q) { return v < q.x; });
    if ((at == tf.opacity.end() || at->x > x) && (at == tf.opacity.begin() || (at - 1)->x < x)) {
      tf.opacity.insert(at, {x, editor_.alphaAtY(p.y())});
      editor_.edited();
    }
  }
}

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent) {
  canvas_ = new TransferFunctionCanvas(*this);
  presets_ = new QComboBox;
  presets_->addItem("preset…");
  for (const std::string& name : TransferFunction::presetNames()) presets_->addItem(QString::fromStdString(name));
  connect(presets_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (i <= 0) return;
    loadPreset(presets_->itemText(i).toStdString());
    presets_->setCurrentIndex(0);
  });
  auto* open = new QPushButton("Load…");
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Load transfer function", QString(), "Transfer functions (*.json)");
    std::string why;
    if (!path.isEmpty() && !loadPreset(path.toStdString(), &why)) QMessageBox::warning(this, "Transfer function", QString::fromStdString(why));
  });
  auto* saveButton = new QPushButton("Save…");
  connect(saveButton, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save transfer function", "transfer-function.json", "Transfer functions (*.json)");
    if (path.isEmpty()) return;
    try {
      save(path.toStdString());
    } catch (const std::exception& e) {
      QMessageBox::warning(this, "Transfer function", QString::fromStdString(e.what()));
    }
  });
  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(presets_, 1);
  row->addWidget(open);
  row->addWidget(saveButton);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(row);
  layout->addWidget(canvas_, 1);
  tf_ = TransferFunction::load("t1-brain");
}

void TransferFunctionEditor::setVolume(const ImageF& volume) {
  // A plain count per bin: ITK's histogram filter would need an ITK image copy for this.
  float lo = INFINITY, hi = -INFINITY;
  for (float v : volume.voxels)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) hi = lo + 1;
  histogram_.assign(kBins, 0.0);
  const double scale = kBins / double(hi - lo);
  for (float v : volume.voxels)
    if (std::isfinite(v)) histogram_[std::size_t(std::clamp(int((double(v) - lo) * scale), 0, kBins - 1))] += 1;
  lo_ = lo;
  hi_ = hi;
  canvas_->update();
}

void TransferFunctionEditor::setDomain(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return;
  lo_ = lo;
  hi_ = hi;
  canvas_->update();
}

void TransferFunctionEditor::setTransferFunction(const TransferFunction& tf) {
  tf_ = tf;
  canvas_->update();
}

bool TransferFunctionEditor::loadPreset(const std::string& presetOrPath, std::string* why) {
  try {
    tf_ = TransferFunction::load(presetOrPath);
  } catch (const InputError& e) {
    if (why) *why = e.what();
    return false;
  }
  edited();
  return true;
}

void TransferFunctionEditor::save(const std::string& path) const {
  PendingFile pending(path);
  {
    std::ofstream out(pending.temporaryPath());
    out << tf_.toJson();
    if (!out) throw InputError(path, "cannot write the transfer function");
  }
  pending.commit();
}

QRectF TransferFunctionEditor::curveRect() const { return QRectF(canvas_->rect()).adjusted(6, 6, -6, -30); }

QRectF TransferFunctionEditor::colorBarRect() const {
  const QRectF c = curveRect();
  return {c.left(), c.bottom() + 12, c.width(), 14};
}

double TransferFunctionEditor::valueAtX(double x) const {
  const QRectF c = curveRect();
  return lo_ + (hi_ - lo_) * std::clamp((x - c.left()) / std::max(1.0, c.width()), 0.0, 1.0);
}

double TransferFunctionEditor::xOfValue(double v) const {
  const QRectF c = curveRect();
  return c.left() + c.width() * (v - lo_) / (hi_ - lo_);
}

double TransferFunctionEditor::alphaAtY(double y) const {
  const QRectF c = curveRect();
  const double s = std::clamp((c.bottom() - y) / std::max(1.0, c.height()), 0.0, 1.0);
  return s * s; // the axis is square-root scaled
}

double TransferFunctionEditor::yOfAlpha(double a) const {
  const QRectF c = curveRect();
  return c.bottom() - c.height() * std::sqrt(std::clamp(a, 0.0, 1.0));
}

QPointF TransferFunctionEditor::opacityPointPosition(int index) const {
  const auto& p = tf_.opacity.at(std::size_t(index));
  return {xOfValue(p.x), yOfAlpha(p.alpha)};
}

QPointF TransferFunctionEditor::colorPointPosition(int index) const {
  return {xOfValue(tf_.color.at(std::size_t(index)).x), colorBarRect().center().y()};
}

void TransferFunctionEditor::edited() {
  canvas_->update();
  emit transferFunctionChanged();
}

} // namespace tv
