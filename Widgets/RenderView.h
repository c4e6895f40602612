#pragma once
/// A 3D view of TumorComparison (TCV or TIC). It renders off the UI thread through the
/// RenderScheduler - coarse (2 mm steps, half size) while the user drags, full when idle -
/// only when an edit changed what its request holds (TumorComparison::dependencies); the
/// lens ring is drawn over the last frame in the paint step, so moving the lens re-renders
/// no context view. It edits the linked state:
///  - left drag: orbit (shared by both views);
///  - left drag on the red lens ring: lens radius;
///  - Shift + left drag: the lens centre follows the first hit under the cursor;
///  - right drag: a ruler between the first hits under its ends, its length in mm by the
///    cursor;
///  - hover: the cursor moves to the first hit (the 2D views follow).
#include "ComparisonStateModel.h"
#include "RenderScheduler.h"

#include <QImage>
#include <QWidget>

#include <optional>

namespace tv {

class RenderView : public QWidget {
  Q_OBJECT
public:
  enum class Kind { Context, Closeup };
  RenderView(ComparisonStateModel& model, Kind kind, QWidget* parent = nullptr);
  ~RenderView() override;

  /// Renders now, on this thread (tests, screenshots); `coarse` as while dragging.
  void renderNow(bool coarse = false);
  /// Cancels and waits for a render in flight, if any (before the study changes).
  void cancelRender();
  /// Waits for a render in flight, if any.
  void waitForRender();
  /// The last frame as rendered (without the lens ring).
  const RenderResult& lastResult() const { return last_; }
  double lastFrameMs(bool coarse) const { return coarse ? coarseMs_ : fullMs_; }
  /// Frames started so far, now or scheduled (also those cancelled): tests count renders.
  int renderCount() const { return scheduler_.started(); }
  /// First hit of the last render under a widget position, if the ray hit a surface.
  std::optional<glm::dvec3> hitAt(const QPoint& position) const;
  std::optional<double> rulerMm() const { return rulerMm_; }
  /// The lens ring (centre x, y and radius, widget pixels) of the current state.
  glm::dvec3 lensRing() const;

signals:
  void frameRendered(double ms, bool coarse);

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void resizeEvent(QResizeEvent*) override;

private:
  enum class Drag { None, Orbit, Radius, Centre, Ruler };
  struct Frame {
    RenderResult image;
    Camera camera; ///< the request's: the lens ring is drawn with it
  };
  using Scheduler = RenderScheduler<Frame>;
  /// The render of the current state as a self-contained job for any thread.
  Scheduler::Job job(bool coarse);
  void show(Scheduler::Scheduled&& frame);
  void schedule(bool coarse);
  QPoint toImage(const QPoint& widget) const;

  ComparisonStateModel& model_;
  Kind kind_;
  RenderResult last_;
  Camera lastCamera_;
  QImage frame_;  ///< the last frame as shown, without the ring
  QImage shown_;  ///< with the lens ring of the current state
  bool ringStale_ = true;
  double coarseMs_ = 0, fullMs_ = 0;
  Drag drag_ = Drag::None;
  QPoint pressed_;
  double pressAzimuth_ = 0, pressElevation_ = 0, pressRadius_ = 0;
  std::optional<glm::dvec3> rulerStart_, rulerEnd_;
  std::optional<double> rulerMm_;
  QPoint rulerAt_;
  Scheduler scheduler_; ///< last: destroyed (and its frame in flight stopped) first
};

} // namespace tv
