#include "MainWindow.h"

#include "SampleStudyGenerator.h"
#include "PacsQueryDialog.h"
#include "StudyBrowserDialog.h"

#include "Pacs/StudyResultsStore.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPluginLoader>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTime>
#include <QToolBar>
#include <QtConcurrent>

namespace tv {

QVector<LoadedModule> loadModules(QStringList* errors) {
  QStringList folders;
  for (const QString& p : qEnvironmentVariable("TUMORVIS_PLUGIN_PATH").split(':', Qt::SkipEmptyParts)) folders << p;
  const QString here = QCoreApplication::applicationDirPath();
  folders << here + "/plugins" << here + "/../plugins" << here + "/../../plugins" << here + "/../lib/tumorvis/plugins";
  QVector<LoadedModule> modules;
  QStringList seen;
  for (const QString& folder : folders) {
    const QDir dir(folder);
    if (!dir.exists()) continue;
    for (const QString& file : dir.entryList(QStringList() << "*.so", QDir::Files)) {
      QPluginLoader loader(dir.absoluteFilePath(file));
      auto* plugin = qobject_cast<ModuleInterface*>(loader.instance());
      if (!plugin) {
        if (errors) *errors << dir.absoluteFilePath(file) + ": " + loader.errorString();
        continue;
      }
      if (seen.contains(plugin->id())) continue;
      seen << plugin->id();
      modules.push_back({plugin, dir.absoluteFilePath(file)});
    }
  }
  return modules;
}

MainWindow::MainWindow(const QVector<LoadedModule>& modules, bool interactive) : modules_(modules), interactive_(interactive) {
  setWindowTitle("Tumorvis");
  resize(1400, 900);
  stack_ = new QStackedWidget;
  setCentralWidget(stack_);
  selector_ = new QComboBox;
  auto* bar = addToolBar("Modules");
  bar->setObjectName("modules");
  bar->addWidget(new QLabel(" Module: "));
  bar->addWidget(selector_);
  for (const LoadedModule& m : modules_) {
    selector_->addItem(m.plugin->title(), m.plugin->id());
    ModuleWidget* w = m.plugin->create(stack_);
    widgets_.push_back(w);
    stack_->addWidget(w);
    connect(w, &ModuleWidget::progress, this, [this](double f, const QString& stage) {
      progress_->setVisible(true);
      cancel_->setVisible(true);
      progress_->setValue(int(f * 100));
      message_->setText(stage);
    });
    connect(w, &ModuleWidget::studyOpened, this, [this, w](const QString& folder) {
      progress_->setVisible(false);
      cancel_->setVisible(false);
      message_->setText("opened " + QFileInfo(folder).fileName());
      log("opened " + folder);
      addRecent(folder);
      openStudy_ = folder;
      emit studyReady();
    });
    connect(w, &ModuleWidget::failed, this, [this](const QString& text) {
      progress_->setVisible(false);
      cancel_->setVisible(false);
      message_->setText(text);
      log("error: " + text);
      if (interactive_) QMessageBox::warning(this, "Tumorvis", text);
      emit studyFailed(text);
    });
  }
  connect(selector_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) { selectModule(index); });

  auto* file = menuBar()->addMenu("&File");
  file->addAction("&Import DICOM folder…", this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, "Import DICOM folder");
    if (!folder.isEmpty()) importFolder(folder);
  });
  file->addAction("Query &PACS…", this, &MainWindow::queryPacs);
  file->addAction("Send results to PA&CS", this, &MainWindow::sendResultsToPacs);
  file->addAction("Open &DICOM folder…", this, [this] { chooseFolder(true); });
  file->addAction("Open &study…", this, [this] { chooseFolder(false); });
  file->addAction("Open s&ample study", this, &MainWindow::openSample);
  recent_ = file->addMenu("&Recent studies");
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close);

  auto* dock = new QDockWidget("Log", this);
  dock->setObjectName("log");
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  dock->setMaximumHeight(110);
  // Screenshots (tests, README) show no clock times or machine paths.
  if (!interactive_) dock->hide();

  message_ = new QLabel("ready");
  progress_ = new QProgressBar;
  progress_->setMaximumWidth(220);
  progress_->setVisible(false);
  cancel_ = new QPushButton("Cancel");
  cancel_->setVisible(false);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (ModuleWidget* m = currentModule()) m->cancel();
  });
  statusBar()->addWidget(message_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);

  QSettings settings;
  if (interactive_) {
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
  }
  const int last = selector_->findData(settings.value("module", "TumorComparison").toString());
  if (last >= 0) selector_->setCurrentIndex(last);
  rebuildRecentMenu();
}

ModuleWidget* MainWindow::currentModule() const {
  return widgets_.isEmpty() ? nullptr : widgets_[std::max(0, selector_->currentIndex())];
}

bool MainWindow::selectModule(const QString& id) {
  const int index = selector_->findData(id);
  if (index >= 0) selector_->setCurrentIndex(index);
  return index >= 0;
}

void MainWindow::selectModule(int index) {
  stack_->setCurrentIndex(index);
  QSettings().setValue("module", selector_->itemData(index));
}

void MainWindow::log(const QString& line) { log_->appendPlainText(QTime::currentTime().toString("HH:mm:ss ") + line); }

void MainWindow::openStudy(const QString& folder, const QString& transforms) {
  ModuleWidget* m = currentModule();
  if (!m) {
    emit studyFailed("no module loaded (see --list-modules)");
    return;
  }
  openTransforms_ = transforms;
  log("opening " + folder + (transforms.isEmpty() ? " (registering every series)" : " with transforms " + transforms));
  m->openStudy(folder, transforms);
}

void MainWindow::openSample() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/sample-study";
  if (QFileInfo(folder + "/study.json").exists()) {
    openStudy(folder);
    return;
  }
  log("generating the sample study in " + folder);
  message_->setText("generating the sample study");
  QDir().mkpath(QFileInfo(folder).path());
  auto* watcher = new QFutureWatcher<QString>(this);
  connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, folder] {
    const QString error = watcher->result();
    watcher->deleteLater();
    if (!error.isEmpty()) {
      log("error: " + error);
      emit studyFailed(error);
      return;
    }
    openStudy(folder);
  });
  watcher->setFuture(QtConcurrent::run([folder]() -> QString {
    try {
      sample::generateSampleStudy(folder.toStdString(), {TUMORVIS_CH2_PATH});
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

void MainWindow::chooseFolder(bool dicom) {
  const QString folder = QFileDialog::getExistingDirectory(this, dicom ? "Open DICOM folder" : "Open study");
  if (folder.isEmpty()) return;
  // A folder of DICOM files without a manifest is an archive export: import it first.
  if (dicom && !QFileInfo(folder + "/study.json").exists()) importFolder(folder);
  else openStudy(folder);
}

namespace {
struct ScanOutcome {
  ImportCandidates candidates;
  QString error;
};

/// "TV-0001_20240105_20240406": a folder name from the patient and dates, nothing else.
QString importFolderName(const StudyImportPlan& plan) {
  QString name = QString::fromStdString(plan.patientId + "_" + plan.timePoints[0].date + "_" + plan.timePoints[1].date);
  for (QChar& c : name)
    if (!c.isLetterOrNumber() && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}
} // namespace

void MainWindow::importFolder(const QString& folder) {
  log("scanning " + folder + " for DICOM series");
  message_->setText("scanning " + folder);
  auto* scan = new QFutureWatcher<ScanOutcome>(this);
  connect(scan, &QFutureWatcher<ScanOutcome>::finished, this, [this, scan] {
    const ScanOutcome outcome = scan->result();
    scan->deleteLater();
    if (!outcome.error.isEmpty()) {
      log("error: " + outcome.error);
      message_->setText(outcome.error);
      if (interactive_) QMessageBox::warning(this, "Tumorvis", outcome.error);
      emit studyFailed(outcome.error);
      return;
    }
    StudyBrowserDialog browser(outcome.candidates, this);
    emit studyBrowserShown(&browser);
    if (browser.exec() != QDialog::Accepted) {
      message_->setText("import cancelled");
      return;
    }
    const StudyImportPlan plan = browser.plan();
    const QString target = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/imported/" +
                           importFolderName(plan);
    QDir().mkpath(QFileInfo(target).path());
    log("importing into " + target);
    auto* write = new QFutureWatcher<QString>(this);
    connect(write, &QFutureWatcher<QString>::finished, this, [this, write, target] {
      const QString error = write->result();
      write->deleteLater();
      if (!error.isEmpty()) {
        log("error: " + error);
        if (interactive_) QMessageBox::warning(this, "Tumorvis", error);
        emit studyFailed(error);
        return;
      }
      openStudy(target);
    });
    write->setFuture(QtConcurrent::run([plan, target]() -> QString {
      try {
        writeImportedStudy(plan, target.toStdString());
        return {};
      } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
      }
    }));
  });
  scan->setFuture(QtConcurrent::run([folder]() -> ScanOutcome {
    try {
      return {scanImportCandidates(folder.toStdString()), {}};
    } catch (const std::exception& e) {
      return {{}, QString::fromStdString(e.what())};
    }
  }));
}

void MainWindow::queryPacs() {
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/pacs";
  PacsQueryDialog dialog(cache, this);
  connect(&dialog, &PacsQueryDialog::failed, this, [this](const QString& text) { log("PACS: " + text); });
  emit pacsDialogShown(&dialog);
  if (dialog.exec() != QDialog::Accepted || dialog.retrievedFolder().isEmpty()) return;
  log("retrieved from " + QString::fromStdString(dialog.connection().label()) + " into " + dialog.retrievedFolder());
  importFolder(dialog.retrievedFolder());
}

void MainWindow::sendResultsToPacs() {
  if (openStudy_.isEmpty()) {
    const QString text = "no study is open: open or import one first";
    message_->setText(text);
    emit resultsSent(text, false);
    return;
  }
  const PacsConnection connection = PacsQueryDialog::savedConnection();
  const QString study = openStudy_, transforms = openTransforms_;
  const QString work = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/pacs-outbox/" +
                       QFileInfo(study).fileName();
  log("sending the SEG export of " + study + " to " + QString::fromStdString(connection.label()));
  message_->setText("building the tumor index and sending its SEG export");
  auto* watcher = new QFutureWatcher<std::pair<QString, bool>>(this);
  connect(watcher, &QFutureWatcher<std::pair<QString, bool>>::finished, this, [this, watcher] {
    const auto [text, ok] = watcher->result();
    watcher->deleteLater();
    message_->setText(text);
    log(ok ? text : "error: " + text);
    if (!ok && interactive_) QMessageBox::warning(this, "Tumorvis", text);
    emit resultsSent(text, ok);
  });
  watcher->setFuture(QtConcurrent::run([connection, study, transforms, work]() -> std::pair<QString, bool> {
    try {
      const auto outcomes = storeStudyResults(connection, study.toStdString(), transforms.toStdString(), work.toStdString());
      std::size_t sent = 0;
      for (const auto& o : outcomes) sent += o.sent();
      const QString text = QString("stored %1 of %2 SEG instances on %3")
                               .arg(sent)
                               .arg(outcomes.size())
                               .arg(QString::fromStdString(connection.label()));
      return {text, sent == outcomes.size()};
    } catch (const std::exception& e) {
      return {QString::fromStdString(e.what()), false};
    }
  }));
}

void MainWindow::addRecent(const QString& folder) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(folder);
  recent.prepend(folder);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue("recent", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_->clear();
  for (const QString& folder : QSettings().value("recent").toStringList())
    recent_->addAction(folder, this, [this, folder] { openStudy(folder); });
  recent_->setEnabled(!recent_->isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (interactive_) {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
  }
  e->accept();
}

} // namespace tv
