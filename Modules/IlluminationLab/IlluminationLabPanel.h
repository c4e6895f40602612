#pragma once
/// The IlluminationLab panel: four views of one volume, each with its illumination model,
/// one camera for all (drag to orbit), the knobs of the active view's model, and the
/// accuracy bench's time and error for each of those knobs. Glue only: Logic's
/// IlluminationLab renders and measures.
#include "ModuleInterface.h"
#include "RenderScheduler.h"

#include "Lab/IlluminationLab.h"

#include <QFutureWatcher>
#include <QImage>

#include <array>
#include <functional>
#include <memory>

class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QTableWidget;

namespace tv {

class TransferFunctionEditor;

class IlluminationLabPanel : public ModuleWidget {
  Q_OBJECT
public:
  explicit IlluminationLabPanel(QWidget* parent = nullptr);
  ~IlluminationLabPanel() override;
  void openStudy(const QString& folder, const QString& transforms) override;
  void cancel() override;
  void finishRendering() override;
  QString status() const override;

  IlluminationLab& lab() { return lab_; }
  static constexpr int kSlots = 4;
  void setSlotModel(int slot, IlluminationModel model);
  void setActiveSlot(int slot);
  /// Renders every view now, on this thread.
  void renderNow();
  /// Frames of the four views started so far (also those cancelled).
  int renderCount() const { return scheduler_.started(); }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  TransferFunctionEditor* tfEditor_ = nullptr;
  struct Frames {
    std::array<QImage, kSlots> images;
    std::array<double, kSlots> ms{};
    std::array<QString, kSlots> built;
  };
  using Scheduler = RenderScheduler<Frames>;
  /// The renders of every view as a self-contained job: requests and graphs are taken here,
  /// on the UI thread (a coarse frame: a quarter of the side).
  Scheduler::Job job(bool coarse);
  static Frames renderFrames(const std::array<RenderRequest, kSlots>& requests, const std::array<EffectGraph*, kSlots>& graphs,
                             ProgressReporter& progress);
  void schedule(bool coarse = false);
  void display(const Frames& frames, bool coarse);
  void rebuildKnobs();
  void measure();

  IlluminationLab lab_;
  std::array<IlluminationModel, kSlots> models_{IlluminationModel::Phong, IlluminationModel::DirectionalOcclusion,
                                               IlluminationModel::ShadowVolume, IlluminationModel::SphericalHarmonics};
  std::array<QLabel*, kSlots> views_{};
  std::array<QLabel*, kSlots> captions_{};
  std::array<QComboBox*, kSlots> selectors_{};
  std::array<double, kSlots> frameMs_{};
  int active_ = 0;
  QFormLayout* knobs_ = nullptr;
  QWidget* knobBox_ = nullptr;
  QPushButton* measureButton_ = nullptr;
  QTableWidget* table_ = nullptr;
  QFutureWatcher<QString> loading_;
  QFutureWatcher<QString> measuring_;
  QPoint pressed_;
  double pressAzimuth_ = 0, pressElevation_ = 0;
  bool dragging_ = false;
  std::vector<bench::AccuracyRow> measured_;
  std::unique_ptr<ImageF> loaded_;
  QString loadingFolder_;
  Scheduler scheduler_; ///< last: destroyed (and its frame in flight stopped) first
};

} // namespace tv
