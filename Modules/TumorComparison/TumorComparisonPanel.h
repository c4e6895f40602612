#pragma once
/// The TumorComparison panel (thesis figure 7.1): TCV and TIC side by side, the axial,
/// coronal and sagittal slices and the ellipsoid diagram beneath, the ring diagram at the
/// side with the overlap table and the colour legend, the surface change closeup with its mask and
/// time-point controls on the right. Glue only: the views
/// are Widgets, the behaviour is Logic's TumorComparison.
#include "ModuleInterface.h"

#include "ChangeView.h"
#include "ComparisonStateModel.h"
#include "EllipsoidDiagramView.h"
#include "OverlapLegendWidget.h"
#include "OverlapTableWidget.h"
#include "RenderView.h"
#include "RingDiagramWidget.h"
#include "SliceView.h"
#include "TransferFunctionEditor.h"

#include <QFutureWatcher>

class QCheckBox;
class QComboBox;

#include <array>
#include <memory>

namespace tv {

class TumorComparisonPanel : public ModuleWidget {
  Q_OBJECT
public:
  explicit TumorComparisonPanel(QWidget* parent = nullptr);
  ~TumorComparisonPanel() override;
  void openStudy(const QString& folder, const QString& transforms) override;
  void cancel() override;
  void finishRendering() override;
  QString status() const override;

  TumorComparison& module() { return module_; }
  ComparisonStateModel& model() { return model_; }
  RenderView& contextView() { return *tcv_; }
  RenderView& closeupView() { return *tic_; }
  RingDiagramWidget& ring() { return *ring_; }
  SliceView& slice(SliceAxis axis) { return *slices_[std::size_t(int(axis))]; }
  EllipsoidDiagramView& ellipsoids() { return *ellipsoids_; }
  OverlapTableWidget& table() { return *table_; }
  ChangeView& changeView() { return *change_; }
  TransferFunctionEditor& contextTransferFunction() { return *contextTf_; }

private:
  TumorComparison module_;
  ComparisonStateModel model_{module_};
  RenderView* tcv_;
  RenderView* tic_;
  RingDiagramWidget* ring_;
  std::array<SliceView*, 3> slices_{};
  EllipsoidDiagramView* ellipsoids_;
  OverlapTableWidget* table_;
  ChangeView* change_;
  TransferFunctionEditor* contextTf_;
  QCheckBox* brainOnly_;
  QComboBox* clip_;
  QString studyFolder_;
  /// The editors follow the module's state after a load (or a time-point change).
  void showLoadedStudy();
  void restoreContextSettings();
  void saveContextSettings();
  struct Loaded;
  QFutureWatcher<std::shared_ptr<Loaded>> loading_;
  std::unique_ptr<ProgressReporter> loadProgress_;
  QString loadingFolder_;
};

} // namespace tv
