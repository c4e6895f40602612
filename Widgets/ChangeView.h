#pragma once
/// The change closeup of TumorComparison (Logic/Comparison/ChangeCloseup): one mask between
/// two time points, coloured by the signed change, with the closeup's camera and lens. It
/// renders off the UI thread through the RenderScheduler - half size while the user drags,
/// full when idle - says which
/// time point is which, and edits the linked state:
///  - left drag: orbit (shared with the other 3D views);
///  - hover: the change under the cursor (signed mm, direction, voxel and LPS position) in
///    the view's readout, and the cursor moves there (the 2D views follow).
#include "ComparisonStateModel.h"
#include "RenderScheduler.h"

#include <QImage>
#include <QWidget>

namespace tv {

class ChangeView : public QWidget {
  Q_OBJECT
public:
  explicit ChangeView(ComparisonStateModel& model, QWidget* parent = nullptr);
  ~ChangeView() override;

  /// Renders now, on this thread (tests, screenshots); `coarse` as while dragging.
  void renderNow(bool coarse = false);
  /// Cancels and waits for a render in flight, if any (before the study changes).
  void cancelRender();
  void waitForRender();
  const ChangeCloseupResult& lastResult() const { return last_; }
  double lastFrameMs(bool coarse) const { return coarse ? coarseMs_ : fullMs_; }
  /// Frames started so far (also those cancelled).
  int renderCount() const { return scheduler_.started(); }
  /// The readout of the last hover: empty when the cursor is on no surface.
  QString hoverText() const { return hover_; }
  /// "T2: time point 1 (before) -> time point 2 (after)" for the state's selection.
  QString caption() const;

signals:
  void frameRendered(double ms, bool coarse);

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void resizeEvent(QResizeEvent*) override;

private:
  struct Frame {
    ChangeCloseupResult result;
    QImage shown;
  };
  using Scheduler = RenderScheduler<Frame>;
  Scheduler::Job job(bool coarse) const;
  void schedule(bool coarse);
  void show(Scheduler::Scheduled&& frame);

  ComparisonStateModel& model_;
  ChangeCloseupResult last_;
  QImage shown_;
  QString hover_;
  double coarseMs_ = 0, fullMs_ = 0;
  bool dragging_ = false;
  QPoint pressed_;
  double pressAzimuth_ = 0, pressElevation_ = 0;
  Scheduler scheduler_; ///< last: destroyed (and its frame in flight stopped) first
};

} // namespace tv
