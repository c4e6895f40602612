#include "IlluminationLabPanel.h"

#include "BenchTable.h"

#include "ImageConversion.h"
#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/VolumeRenderer.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "TransferFunctionEditor.h"
#include <QtConcurrent>

namespace tv {

IlluminationLabPanel::IlluminationLabPanel(QWidget* parent)
    : ModuleWidget(parent),
      scheduler_([this](bool coarse) { return job(coarse); }, [this](Scheduler::Scheduled&& f) { display(f.frame, f.coarse); }) {
  auto* grid = new QGridLayout(this);
  for (int s = 0; s < kSlots; ++s) {
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(2, 2, 2, 2);
    selectors_[std::size_t(s)] = new QComboBox;
    for (const ModelInfo& m : illuminationModels()) selectors_[std::size_t(s)]->addItem(m.name, int(m.model));
    selectors_[std::size_t(s)]->setCurrentIndex(selectors_[std::size_t(s)]->findData(int(models_[std::size_t(s)])));
    connect(selectors_[std::size_t(s)], qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this, s](int) { setSlotModel(s, IlluminationModel(selectors_[std::size_t(s)]->currentData().toInt())); });
    views_[std::size_t(s)] = new QLabel;
    views_[std::size_t(s)]->setMinimumSize(200, 200);
    views_[std::size_t(s)]->setAlignment(Qt::AlignCenter);
    views_[std::size_t(s)]->setStyleSheet("background: black");
    views_[std::size_t(s)]->installEventFilter(this);
    captions_[std::size_t(s)] = new QLabel("-");
    layout->addWidget(selectors_[std::size_t(s)]);
    layout->addWidget(views_[std::size_t(s)], 1);
    layout->addWidget(captions_[std::size_t(s)]);
    grid->addWidget(box, s / 2, s % 2);
  }
  auto* side = new QWidget;
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->addWidget(new QLabel("Knobs of the active view (click a view)"));
  knobBox_ = new QWidget;
  knobs_ = new QFormLayout(knobBox_);
  sideLayout->addWidget(knobBox_);
  // The TF of all four views; the same JSON `render --tf` reads.
  sideLayout->addWidget(new QLabel("Transfer function (all views)"));
  tfEditor_ = new TransferFunctionEditor;
  tfEditor_->setTransferFunction(TransferFunction::load(lab_.transferFunction));
  connect(tfEditor_, &TransferFunctionEditor::transferFunctionChanged, this, [this] {
    lab_.editedTransferFunction = tfEditor_->transferFunction();
    schedule(true);
  });
  sideLayout->addWidget(tfEditor_);
  measureButton_ = new QPushButton("Measure its knobs (accuracy bench)");
  connect(measureButton_, &QPushButton::clicked, this, &IlluminationLabPanel::measure);
  sideLayout->addWidget(measureButton_);
  table_ = makeBenchTable();
  sideLayout->addWidget(table_, 1);
  grid->addWidget(side, 0, 2, 2, 1);
  grid->setColumnStretch(0, 2);
  grid->setColumnStretch(1, 2);
  grid->setColumnStretch(2, 1);

  connect(&loading_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = loading_.result();
    if (!error.isEmpty()) {
      emit failed(error);
      return;
    }
    scheduler_.cancel();
    measuring_.waitForFinished(); // a measurement reads the volume being replaced
    lab_.load(std::move(*loaded_));
    loaded_.reset();
    tfEditor_->setVolume(lab_.volume());
    rebuildKnobs();
    schedule();
    emit studyOpened(loadingFolder_);
  });
  connect(&measuring_, &QFutureWatcher<QString>::finished, this, [this] {
    measureButton_->setEnabled(true);
    if (!measuring_.result().isEmpty()) {
      emit failed(measuring_.result());
      return;
    }
    showBenchRows(table_, measured_);
    emit progress(1.0, "measured");
  });
  rebuildKnobs();
}

IlluminationLabPanel::~IlluminationLabPanel() {
  scheduler_.cancel();
  loading_.waitForFinished();
  measuring_.waitForFinished();
}

void IlluminationLabPanel::openStudy(const QString& folder, const QString&) {
  if (loading_.isRunning()) return;
  loadingFolder_ = folder;
  const std::string path = folder.toStdString();
  loading_.setFuture(QtConcurrent::run([this, path]() -> QString {
    try {
      loaded_ = std::make_unique<ImageF>(IlluminationLab::readVolume(path));
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

void IlluminationLabPanel::cancel() { scheduler_.cancel(); }

IlluminationLabPanel::Scheduler::Job IlluminationLabPanel::job(bool coarse) {
  if (!lab_.loaded()) return {};
  // Settings are copied for the worker; the lab's graphs are used by one render at a time.
  const int size = std::max(64, std::min(views_[0]->width(), views_[0]->height()));
  const int width = coarse ? size / 4 : size, height = width;
  std::array<RenderRequest, kSlots> requests;
  std::array<EffectGraph*, kSlots> graphs{};
  for (int s = 0; s < kSlots; ++s) {
    requests[std::size_t(s)] = lab_.request(models_[std::size_t(s)], width, height);
    graphs[std::size_t(s)] = &lab_.graph(models_[std::size_t(s)]);
  }
  return [requests, graphs](ProgressReporter& progress) { return renderFrames(requests, graphs, progress); };
}

IlluminationLabPanel::Frames IlluminationLabPanel::renderFrames(const std::array<RenderRequest, kSlots>& requests,
                                                                 const std::array<EffectGraph*, kSlots>& graphs,
                                                                 ProgressReporter& progress) {
  Frames f;
  for (int s = 0; s < kSlots; ++s) {
    const RenderResult r = renderVolume(requests[std::size_t(s)], *graphs[std::size_t(s)], progress);
    f.images[std::size_t(s)] = toQImage(r);
    f.ms[std::size_t(s)] = r.passMs.count("raycast") ? r.passMs.at("raycast") : r.passMs.count("slicing") ? r.passMs.at("slicing") : 0;
    f.built[std::size_t(s)] = r.built.empty() ? QString() : QString(" +build %1 ms").arg(r.passMs.at("auxiliary"), 0, 'f', 0);
  }
  return f;
}

void IlluminationLabPanel::schedule(bool coarse) {
  if (lab_.loaded()) scheduler_.request(coarse);
}

void IlluminationLabPanel::display(const Frames& f, bool coarse) {
  for (int s = 0; s < kSlots; ++s) {
    QLabel* view = views_[std::size_t(s)];
    view->setPixmap(QPixmap::fromImage(f.images[std::size_t(s)]).scaled(view->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
    frameMs_[std::size_t(s)] = f.ms[std::size_t(s)];
    captions_[std::size_t(s)]->setText(QString("%1%2: frame %3 ms%4")
                                           .arg(s == active_ ? "▶ " : "")
                                           .arg(modelInfo(models_[std::size_t(s)]).name)
                                           .arg(f.ms[std::size_t(s)], 0, 'f', 0)
                                           .arg(f.built[std::size_t(s)] + (coarse ? " (coarse)" : "")));
  }
}

void IlluminationLabPanel::renderNow() { scheduler_.renderNow(false); }

void IlluminationLabPanel::finishRendering() {
  loading_.waitForFinished();
  QCoreApplication::processEvents();
  renderNow();
}

QString IlluminationLabPanel::status() const {
  QStringList parts;
  for (int s = 0; s < kSlots; ++s) parts << QString("%1 %2 ms").arg(modelInfo(models_[std::size_t(s)]).name).arg(frameMs_[std::size_t(s)], 0, 'f', 0);
  return parts.join(" | ");
}

void IlluminationLabPanel::setSlotModel(int slot, IlluminationModel model) {
  models_[std::size_t(slot)] = model;
  if (slot == active_) rebuildKnobs();
  schedule();
}

void IlluminationLabPanel::setActiveSlot(int slot) {
  active_ = slot;
  rebuildKnobs();
  table_->setRowCount(0);
}

void IlluminationLabPanel::rebuildKnobs() {
  while (knobs_->rowCount() > 0) knobs_->removeRow(0);
  const IlluminationModel model = models_[std::size_t(active_)];
  RenderRequest& settings = lab_.settings(model);
  for (const ModelKnob* k : knobsOf(model)) {
    auto* spin = new QDoubleSpinBox;
    spin->setRange(k->lo, k->hi);
    spin->setDecimals(k->integral ? 0 : 3);
    spin->setSingleStep(k->integral ? 1.0 : 0.05);
    spin->setValue(k->get(settings));
    spin->setToolTip(k->meaning);
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, k, model](double v) {
      k->set(lab_.settings(model), v);
      schedule();
    });
    knobs_->addRow(k->name, spin);
  }
}

void IlluminationLabPanel::measure() {
  if (!lab_.loaded() || measuring_.isRunning()) return;
  measureButton_->setEnabled(false);
  emit progress(0.0, QString("measuring %1 (accuracy bench)").arg(modelInfo(models_[std::size_t(active_)]).name));
  const IlluminationModel model = models_[std::size_t(active_)];
  measuring_.setFuture(QtConcurrent::run([this, model]() -> QString {
    try {
      measured_ = lab_.measure(model);
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

bool IlluminationLabPanel::eventFilter(QObject* watched, QEvent* event) {
  for (int s = 0; s < kSlots; ++s) {
    if (watched != views_[std::size_t(s)]) continue;
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (!mouse) return false;
    if (event->type() == QEvent::MouseButtonPress) {
      setActiveSlot(s);
      pressed_ = mouse->pos();
      pressAzimuth_ = lab_.azimuthDeg;
      pressElevation_ = lab_.elevationDeg;
      dragging_ = true;
      scheduler_.setDragging(true);
    } else if (event->type() == QEvent::MouseMove && dragging_) {
      lab_.azimuthDeg = pressAzimuth_ - 0.5 * (mouse->x() - pressed_.x());
      lab_.elevationDeg = std::clamp(pressElevation_ + 0.5 * (mouse->y() - pressed_.y()), -89.0, 89.0);
      schedule(true);
    } else if (event->type() == QEvent::MouseButtonRelease) {
      dragging_ = false;
      scheduler_.setDragging(false);
      schedule(false);
    }
    return false;
  }
  return QWidget::eventFilter(watched, event);
}

} // namespace tv
