#include "TumorComparisonPanel.h"

#include "Core/Error.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QDateTime>
#include <QFileInfo>
#include <QStandardPaths>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace tv {

struct TumorComparisonPanel::Loaded {
  std::optional<TumorComparison::StudyData> data;
  QString error;
  bool cancelled = false;
};

namespace {
/// Progress of the loading worker, delivered to the panel's signal on the UI thread.
class PanelProgress final : public ProgressReporter {
public:
  explicit PanelProgress(ModuleWidget* panel) : panel_(panel) {}
  void report(double fraction, const std::string& stage) override {
    const QString text = QString::fromStdString(stage);
    QMetaObject::invokeMethod(panel_, [panel = panel_, fraction, text] { emit panel->progress(fraction, text); }, Qt::QueuedConnection);
  }

private:
  ModuleWidget* panel_;
};

QWidget* titled(const QString& title, QWidget* view) {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  layout->addWidget(new QLabel(title));
  layout->addWidget(view, 1);
  return box;
}
} // namespace

TumorComparisonPanel::TumorComparisonPanel(QWidget* parent) : ModuleWidget(parent) {
  tcv_ = new RenderView(model_, RenderView::Kind::Context);
  tic_ = new RenderView(model_, RenderView::Kind::Closeup);
  ring_ = new RingDiagramWidget(model_);
  for (int a = 0; a < 3; ++a) slices_[std::size_t(a)] = new SliceView(model_, SliceAxis(a));
  ellipsoids_ = new EllipsoidDiagramView(model_);
  table_ = new OverlapTableWidget(model_);
  auto* overlap = new QCheckBox("overlap regions");
  overlap->setChecked(true);
  connect(overlap, &QCheckBox::toggled, &model_, &ComparisonStateModel::setOverlapMode);
  auto* timePoint = new QComboBox;
  timePoint->addItems({"time point 1", "time point 2"});
  connect(timePoint, qOverload<int>(&QComboBox::currentIndexChanged), &model_, &ComparisonStateModel::setTimePoint);
  auto* plane = new QCheckBox("axial slice in the closeup");
  connect(plane, &QCheckBox::toggled, &model_, &ComparisonStateModel::setShowAxialPlane);

  // The 2D views' display: background, window preset, masks, fusion, change outlines.
  auto* background = new QComboBox;
  background->addItems({"T1", "T2", "PET", "PET over T1"});
  connect(background, qOverload<int>(&QComboBox::currentIndexChanged), &model_,
          [this](int i) { model_.setBackground(SliceBackground(i)); });
  auto* preset = new QComboBox;
  preset->addItem("window preset…");
  for (const std::string& name : windowPresetNames()) preset->addItem(QString::fromStdString(name));
  connect(preset, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, preset](int i) {
    if (i <= 0) return;
    std::string why;
    if (!model_.applyWindowPreset(preset->itemText(i).toStdString(), &why)) emit failed(QString::fromStdString(why));
    preset->setCurrentIndex(0);
  });
  auto slider = [](int value) {
    auto* s = new QSlider(Qt::Horizontal);
    s->setRange(0, 100);
    s->setValue(value);
    return s;
  };
  auto* maskOpacity = slider(45);
  connect(maskOpacity, &QSlider::valueChanged, &model_, [this](int v) { model_.setMaskOpacity(v / 100.0); });
  auto* fusionOpacity = slider(50);
  connect(fusionOpacity, &QSlider::valueChanged, &model_, [this](int v) { model_.setFusionOpacity(v / 100.0); });
  auto* contours = new QCheckBox("mask outlines only");
  connect(contours, &QCheckBox::toggled, &model_, &ComparisonStateModel::setMaskContours);
  auto* nearest = new QCheckBox("nearest background");
  connect(nearest, &QCheckBox::toggled, &model_, &ComparisonStateModel::setNearestBackground);
  auto* change = new QCheckBox("change outlines (the change view's mask: 1 solid, 2 dashed)");
  connect(change, &QCheckBox::toggled, &model_, &ComparisonStateModel::setChangeOutlines);

  // The tumor context view: its TF, the brain restriction and clipping (saved per study).
  contextTf_ = new TransferFunctionEditor;
  connect(contextTf_, &TransferFunctionEditor::transferFunctionChanged, this, [this] {
    model_.setContextTf(contextTf_->transferFunction());
    saveContextSettings();
  });
  brainOnly_ = new QCheckBox("context: brain only");
  brainOnly_->setEnabled(false);
  connect(brainOnly_, &QCheckBox::toggled, this, [this](bool on) {
    model_.setContextInBrain(on);
    saveContextSettings();
  });
  clip_ = new QComboBox;
  clip_->addItems({"no clipping", "clip: in front of the lens", "clip: superior half", "clip: left half", "clip: anterior half",
                   "clip: right half"});
  connect(clip_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int mode) {
    model_.setContextClip(mode);
    saveContextSettings();
  });

  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(4, 4, 4, 4);
  grid->addWidget(titled("Tumor context view", tcv_), 0, 0, 1, 3);
  grid->addWidget(titled("Tumor intersection closeup", tic_), 0, 3, 1, 3);
  auto* bottom = new QWidget;
  auto* row = new QHBoxLayout(bottom);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(titled("Axial", slices_[2]), 1);
  row->addWidget(titled("Coronal", slices_[1]), 1);
  row->addWidget(titled("Sagittal", slices_[0]), 1);
  row->addWidget(titled("Ellipsoids", ellipsoids_), 1);
  grid->addWidget(bottom, 1, 0, 1, 6);
  auto* side = new QWidget;
  side->setMaximumWidth(390); // the views keep the space; the controls wrap into a column
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->addWidget(timePoint);
  sideLayout->addWidget(new QLabel("Overlap ring"));
  sideLayout->addWidget(ring_, 1);
  sideLayout->addWidget(overlap);
  sideLayout->addWidget(plane);
  // The controls below the ring in tabs, so the column stays as tall as the views.
  auto* tabs = new QTabWidget;
  auto page = [tabs](const QString& title, std::initializer_list<QWidget*> widgets) {
    auto* w = new QWidget;
    auto* layout = new QVBoxLayout(w);
    layout->setContentsMargins(2, 2, 2, 2);
    for (QWidget* widget : widgets) layout->addWidget(widget);
    layout->addStretch(1);
    tabs->addTab(w, title);
  };
  auto* legend = new QWidget;
  {
    auto* layout = new QVBoxLayout(legend);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
    layout->addWidget(new QLabel("Colours in every view"));
    layout->addWidget(new OverlapLegendWidget);
  }
  page("Overlaps", {legend});
  page("2D views", {background, preset, new QLabel("mask opacity"), maskOpacity, contours, new QLabel("PET opacity (fused)"),
                    fusionOpacity, nearest, change});
  page("Context view", {contextTf_, brainOnly_, clip_});
  sideLayout->addWidget(tabs, 1);
  grid->addWidget(side, 0, 6, 2, 1);
  grid->setRowStretch(0, 3);
  grid->setRowStretch(1, 2);
  {
    // Surface change closeup (thesis 7.3.4): the view, and below it the mask, the pair of
    // time points and the display options.
    change_ = new ChangeView(model_);
    auto* mask = new QComboBox;
    mask->addItems({"T1", "T2", "PET"});
    auto* pair = new QComboBox;
    pair->addItems({"time point 1 \u2192 2", "time point 2 \u2192 1"});
    auto* arrows = new QCheckBox("arrows");
    auto* heightMap = new QCheckBox("height map \u00d7");
    auto* exaggeration = new QDoubleSpinBox;
    exaggeration->setRange(0.5, 10);
    exaggeration->setSingleStep(0.5);
    exaggeration->setValue(2);
    auto* skeleton = new QCheckBox("skeleton");
    auto selection = [=] {
      const int from = pair->currentIndex();
      model_.setChange(1 << mask->currentIndex(), from, 1 - from);
    };
    auto options = [=] { model_.setChangeOptions(arrows->isChecked(), heightMap->isChecked(), exaggeration->value(), skeleton->isChecked()); };
    connect(mask, qOverload<int>(&QComboBox::currentIndexChanged), this, selection);
    connect(pair, qOverload<int>(&QComboBox::currentIndexChanged), this, selection);
    for (QCheckBox* box : {arrows, heightMap, skeleton}) connect(box, &QCheckBox::toggled, this, options);
    connect(exaggeration, qOverload<double>(&QDoubleSpinBox::valueChanged), this, options);
    // A new study preselects the mask that changed most.
    connect(&model_, &ComparisonStateModel::changed, mask, [this, mask](unsigned parts) {
      if (!(parts & StatePart::Study)) return;
      const QSignalBlocker block(mask);
      mask->setCurrentIndex(model_.state().changeMask == 4 ? 2 : model_.state().changeMask - 1);
    });
    auto* box = new QWidget;
    auto* layout = new QGridLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(titled("Surface change", change_), 0, 0, 1, 3);
    layout->addWidget(mask, 1, 0);
    layout->addWidget(pair, 1, 1, 1, 2);
    layout->addWidget(arrows, 2, 0);
    layout->addWidget(heightMap, 2, 1);
    layout->addWidget(exaggeration, 2, 2);
    layout->addWidget(skeleton, 3, 0);
    layout->setRowStretch(0, 1);
    grid->addWidget(box, 0, 7, 2, 1);
    // As wide as each of the other two 3D views (three columns apiece).
    for (int column = 0; column < 6; ++column) grid->setColumnStretch(column, 1);
    grid->setColumnStretch(7, 3);
  }

  connect(&model_, &ComparisonStateModel::changed, this, [this](unsigned parts) {
    if (parts & StatePart::Study) showLoadedStudy();
  });
  connect(&loading_, &QFutureWatcher<std::shared_ptr<Loaded>>::finished, this, [this] {
    const std::shared_ptr<Loaded> result = loading_.result();
    if (!result || result->cancelled) {
      emit failed("loading " + loadingFolder_ + " cancelled; the previous study stays");
      return;
    }
    if (!result->data) {
      emit failed(result->error);
      return;
    }
    // The views hold pointers into the old study: stop their renders before replacing it.
    tcv_->cancelRender();
    tic_->cancelRender();
    ellipsoids_->cancelRender();
    change_->cancelRender();
    module_.load(std::move(*result->data));
    studyFolder_ = loadingFolder_;
    restoreContextSettings();
    model_.studyLoaded();
    emit studyOpened(loadingFolder_);
  });
}

TumorComparisonPanel::~TumorComparisonPanel() {
  cancel();
  loading_.waitForFinished();
  // The views' renders read the module: stop them and delete the views while it exists
  // (children would otherwise die in ~QWidget, after the members).
  tcv_->cancelRender();
  tic_->cancelRender();
  ellipsoids_->cancelRender();
  change_->cancelRender();
  qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

void TumorComparisonPanel::openStudy(const QString& folder, const QString& transforms) {
  if (loading_.isRunning()) {
    emit failed("a study is still loading");
    return;
  }
  loadingFolder_ = folder;
  loadProgress_ = std::make_unique<PanelProgress>(this);
  ProgressReporter* progress = loadProgress_.get();
  const std::string f = folder.toStdString(), t = transforms.toStdString();
  // Registered transforms are kept per study (path and study.json time), so a study opens
  // without registering the second time.
  const QFileInfo manifest(folder + "/study.json");
  const QString key = QString::number(qHash(manifest.absoluteFilePath() + manifest.lastModified().toString(Qt::ISODate)), 16);
  const std::string cache = (QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/transforms/" + key).toStdString();
  loading_.setFuture(QtConcurrent::run([f, t, cache, progress] {
    auto result = std::make_shared<Loaded>();
    try {
      result->data = TumorComparison::readStudy(f, t, *progress, cache);
    } catch (const Cancelled&) {
      result->cancelled = true;
    } catch (const std::exception& e) {
      result->error = QString::fromStdString(e.what());
    }
    return result;
  }));
}

void TumorComparisonPanel::cancel() {
  if (loadProgress_) loadProgress_->requestCancel();
}

void TumorComparisonPanel::finishRendering() {
  loading_.waitForFinished();
  QCoreApplication::processEvents(); // deliver the loaded study
  tcv_->renderNow();
  tic_->renderNow();
  ellipsoids_->renderNow();
  change_->renderNow();
}

void TumorComparisonPanel::showLoadedStudy() {
  contextTf_->setVolume(module_.context());
  {
    const QSignalBlocker blockTf(contextTf_), blockBrain(brainOnly_), blockClip(clip_);
    contextTf_->setTransferFunction(module_.state().contextTf);
    brainOnly_->setEnabled(module_.hasBrainMask());
    brainOnly_->setChecked(module_.state().contextInBrain);
    clip_->setCurrentIndex(model_.contextClip());
  }
}

namespace {
/// The settings group of one study (its folder): the context view's TF and clipping.
QString studyGroup(const QString& folder) {
  return "TumorComparison/studies/" + QString::number(qHash(QFileInfo(folder).absoluteFilePath()), 16);
}
} // namespace

void TumorComparisonPanel::restoreContextSettings() {
  QSettings settings;
  settings.beginGroup(studyGroup(studyFolder_));
  if (settings.contains("contextTf")) {
    try {
      model_.setContextTf(TransferFunction::fromJson(settings.value("contextTf").toString().toStdString(), "settings"));
    } catch (const InputError&) {
      // A damaged setting: the preset stays.
    }
  }
  if (settings.contains("contextInBrain")) model_.setContextInBrain(settings.value("contextInBrain").toBool());
  try {
    model_.setContextClip(settings.value("contextClip", 0).toInt());
  } catch (const InputError&) {
    // A damaged setting: no clipping.
  }
}

void TumorComparisonPanel::saveContextSettings() {
  if (studyFolder_.isEmpty()) return;
  QSettings settings;
  settings.beginGroup(studyGroup(studyFolder_));
  settings.setValue("contextTf", QString::fromStdString(module_.state().contextTf.toJson()));
  settings.setValue("contextInBrain", module_.state().contextInBrain);
  settings.setValue("contextClip", model_.contextClip());
}

QString TumorComparisonPanel::status() const {
  return QString("TCV %1 ms (dragging %2 ms) | TIC %3 ms (dragging %4 ms)")
             .arg(tcv_->lastFrameMs(false), 0, 'f', 0)
             .arg(tcv_->lastFrameMs(true), 0, 'f', 0)
             .arg(tic_->lastFrameMs(false), 0, 'f', 0)
             .arg(tic_->lastFrameMs(true), 0, 'f', 0) +
         QString(" | change %1 ms (dragging %2 ms)").arg(change_->lastFrameMs(false), 0, 'f', 0).arg(change_->lastFrameMs(true), 0, 'f', 0);
}

} // namespace tv
