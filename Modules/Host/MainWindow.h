#pragma once
/// The workstation's main window: module selector, the module's panel, a log dock, a status
/// bar with progress and cancel, File menu (import or open a DICOM folder, open a study or the
/// sample study, recent studies); window layout, recent studies and the module are kept
/// between runs.
#include "ModuleInterface.h"

#include <QDialog>
#include <QMainWindow>
#include <QVector>

class QComboBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace tv {

struct LoadedModule {
  ModuleInterface* plugin = nullptr;
  QString file;
};

/// Plugins from the plugin folders: $TUMORVIS_PLUGIN_PATH, then next to the executable.
QVector<LoadedModule> loadModules(QStringList* errors = nullptr);

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  MainWindow(const QVector<LoadedModule>& modules, bool interactive);
  ModuleWidget* currentModule() const;
  void openStudy(const QString& folder, const QString& transforms = QString());
  void openSample();
  /// Scans an archive folder, lets the user check the series' roles and the time points in
  /// the study browser, imports the study into the application's data folder and opens it.
  void importFolder(const QString& folder);
  /// File → Query PACS: search, retrieve (C-GET) into the data folder's pacs/ cache, then the
  /// study browser on what arrived.
  void queryPacs();
  /// File → Send results to PACS: the SEG export of the open study (both time points), by
  /// C-STORE to the PACS of the Query PACS settings, off the UI thread.
  void sendResultsToPacs();
  void log(const QString& line);
  /// Shows the module with this id; false when no such module is loaded.
  bool selectModule(const QString& id);

signals:
  void studyReady();
  void studyFailed(const QString& message);
  /// The study browser of importFolder is about to be shown (tests, screenshots).
  void studyBrowserShown(QDialog* browser);
  /// The Query PACS dialog is about to be shown (tests).
  void pacsDialogShown(QDialog* dialog);
  /// Send results to PACS finished: "stored N of M SEG instances on AET@host:port" or the error.
  void resultsSent(const QString& message, bool ok);

protected:
  void closeEvent(QCloseEvent*) override;

private:
  void selectModule(int index);
  void addRecent(const QString& folder);
  void rebuildRecentMenu();
  void chooseFolder(bool dicom);

  QVector<LoadedModule> modules_;
  QVector<ModuleWidget*> widgets_;
  bool interactive_;
  QComboBox* selector_;
  QStackedWidget* stack_;
  QPlainTextEdit* log_;
  QLabel* message_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QMenu* recent_;
  QString openStudy_; ///< the folder of the study the module shows, empty before one is open
  QString openTransforms_; ///< the transforms it was opened with (empty: registered)
};

} // namespace tv
