#pragma once
/// The contract between the workstation and a module plugin (Qt plugin, loaded from the
/// install's plugin folder). A plugin only creates its widget (DESIGN: the plugin class
/// creates and registers, behaviour sits in Logic). Module ids never change once released.
#include <QString>
#include <QWidget>
#include <QtPlugin>

namespace tv {

/// What the host tells a module and hears from it.
class ModuleWidget : public QWidget {
  Q_OBJECT
public:
  using QWidget::QWidget;
  /// Opens a study folder (study.json); `transforms`: a folder of reference-to-series
  /// transforms, empty to register. Reports through the signals; on failure the previous
  /// study stays.
  virtual void openStudy(const QString& folder, const QString& transforms) = 0;
  /// Requests cancellation of long work in progress.
  virtual void cancel() = 0;
  /// Blocks until the module's views show the full-quality frame of the current state
  /// (screenshots, tests).
  virtual void finishRendering() = 0;
  /// One line for the status bar: frame times and the like.
  virtual QString status() const = 0;

signals:
  void progress(double fraction, const QString& stage);
  void studyOpened(const QString& folder);
  void failed(const QString& message);
};

class ModuleInterface {
public:
  virtual ~ModuleInterface() = default;
  virtual QString id() const = 0;    ///< stable: "TumorComparison"
  virtual QString title() const = 0; ///< shown in the module selector
  virtual ModuleWidget* create(QWidget* parent) = 0;
};

} // namespace tv

#define TumorvisModuleInterface_iid "org.tumorvis.ModuleInterface/1"
Q_DECLARE_INTERFACE(tv::ModuleInterface, TumorvisModuleInterface_iid)
