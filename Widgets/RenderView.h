#pragma once
/// A 3D view of TumorComparison (TCV or TIC). It renders off the UI thread - coarse (2 mm
/// steps, half size) while the user drags, full when idle - and edits the linked state:
///  - left drag: orbit (shared by both views);
///  - left drag on the red lens ring: lens radius;
///  - Shift + left drag: the lens centre follows the first hit under the cursor;
///  - right drag: a ruler between the first hits under its ends, its length in mm by the
///    cursor;
///  - hover: the cursor moves to the first hit (the 2D views follow).
#include "ComparisonStateModel.h"

#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>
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
  const RenderResult& lastResult() const { return last_; }
  double lastFrameMs(bool coarse) const { return coarse ? coarseMs_ : fullMs_; }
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
    double ms = 0;
    bool coarse = false;
  };
  /// The render of the current state as a self-contained job for any thread.
  std::function<Frame(ProgressReporter&)> job(bool coarse) const;
  void schedule(bool coarse);
  void finished();
  QPoint toImage(const QPoint& widget) const;

  ComparisonStateModel& model_;
  Kind kind_;
  RenderResult last_;
  QImage shown_;
  double coarseMs_ = 0, fullMs_ = 0;
  QFutureWatcher<Frame> watcher_;
  std::unique_ptr<ProgressReporter> inFlight_;
  bool pending_ = false, pendingCoarse_ = false;
  Drag drag_ = Drag::None;
  QPoint pressed_;
  double pressAzimuth_ = 0, pressElevation_ = 0, pressRadius_ = 0;
  std::optional<glm::dvec3> rulerStart_, rulerEnd_;
  std::optional<double> rulerMm_;
  QPoint rulerAt_;
};

} // namespace tv
