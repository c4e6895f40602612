#pragma once
/// The ellipsoid diagram (thesis figure 7.6): the minimum-volume ellipsoids of the active
/// components, each in its mask's colour at its own opacity (the overlap table's slider),
/// grey outside the lens, the lens ring drawn, the TIC's camera. Logic's CPU renderer
/// (Comparison/EllipsoidDiagramRenderer) draws it off the UI thread through the
/// RenderScheduler (full frames only), so it needs no OpenGL and no display
/// (QT_QPA_PLATFORM=offscreen shows it too).
#include "ComparisonStateModel.h"
#include "RenderScheduler.h"

#include <QImage>
#include <QWidget>

namespace tv {

class EllipsoidDiagramView : public QWidget {
  Q_OBJECT
public:
  explicit EllipsoidDiagramView(ComparisonStateModel& model, QWidget* parent = nullptr);
  ~EllipsoidDiagramView() override;
  /// Renders now, on this thread (tests, screenshots).
  void renderNow();
  /// Cancels and waits for a render in flight, if any.
  void cancelRender();
  const QImage& image() const { return image_; }
  const RenderResult& lastResult() const { return last_; }
  /// Ellipsoids in the last render.
  std::size_t ellipsoidCount() const { return count_; }
  /// Frames started so far (also those cancelled).
  int renderCount() const { return scheduler_.started(); }

protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;

private:
  struct Frame {
    RenderResult image;
    std::size_t ellipsoids = 0;
  };
  using Scheduler = RenderScheduler<Frame>;
  Scheduler::Job job() const;
  void schedule();
  void show(Scheduler::Scheduled&& frame);
  ComparisonStateModel& model_;
  RenderResult last_;
  QImage image_;
  std::size_t count_ = 0;
  Scheduler scheduler_; ///< last: destroyed (and its frame in flight stopped) first
};

} // namespace tv
