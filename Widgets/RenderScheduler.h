#pragma once
/// The one asynchronous render scheduler of the GUI's views (the TumorComparison views and
/// the IlluminationLab panel): one frame at a time on a worker thread, coarse while the user
/// drags and full when idle, the latest request winning.
///  - request(coarse) renders the view's current state. While a frame is in flight the
///    request waits and starts when that frame ends; a full frame in flight is cancelled
///    first, a coarse one finishes (it is cheap, and a drag keeps showing frames).
///  - A coarse frame that ends with nothing waiting and no drag going on is followed by the
///    full frame.
///  - Every frame says whether it was coarse and how long it took (Scheduled): views need
///    not guess it from the image.
/// The job is made on the UI thread (the view copies into it what the worker reads) and
/// runs on the worker with its own CancelToken (Core/Progress.h). A job that throws (also
/// Cancelled) shows nothing.
#include "Core/Progress.h"

#include <QFutureWatcher>
#include <QtConcurrent>

#include <chrono>
#include <functional>
#include <memory>
#include <utility>

namespace tv {

template <class Frame> class RenderScheduler {
public:
  struct Scheduled {
    Frame frame;
    bool coarse = false;
    double ms = 0; ///< the job's wall time
  };
  using Job = std::function<Frame(ProgressReporter&)>;

  /// `makeJob(coarse)`: on the UI thread, the self-contained work of one frame of the current
  /// state, or an empty function when there is nothing to render. `show`: on the UI thread,
  /// a finished frame.
  RenderScheduler(std::function<Job(bool coarse)> makeJob, std::function<void(Scheduled&&)> show)
      : makeJob_(std::move(makeJob)), show_(std::move(show)) {
    QObject::connect(&watcher_, &QFutureWatcherBase::finished, &watcher_, [this] { finished(); });
  }
  RenderScheduler(const RenderScheduler&) = delete;
  RenderScheduler& operator=(const RenderScheduler&) = delete;
  ~RenderScheduler() { cancel(); }

  /// A frame of the current state, coarse or full, as soon as the worker is free.
  void request(bool coarse) {
    if (watcher_.isRunning()) {
      pending_ = true; // the latest request wins
      pendingCoarse_ = coarse;
      if (!inFlightCoarse_) token_->requestCancel();
      return;
    }
    start(coarse);
  }
  /// Renders on this thread now (after the frame in flight, which is not shown) and shows it
  /// (tests, screenshots). Throws what the job throws.
  void renderNow(bool coarse) {
    wait();
    discard_ = true;
    pending_ = false; // this frame is of the state the waiting request wanted
    const Job job = makeJob_(coarse);
    if (!job) return;
    ++started_;
    CancelToken token;
    show_(run(job, token, coarse));
  }
  /// Drops the waiting request, cancels the frame in flight and waits for it (before what
  /// its job points into goes away); that frame is not shown.
  void cancel() {
    pending_ = false;
    if (token_) token_->requestCancel();
    wait();
    discard_ = true;
  }
  /// Waits for the frame in flight, if any.
  void wait() { watcher_.waitForFinished(); }
  /// While a drag goes on, no full frame follows a coarse one by itself.
  void setDragging(bool dragging) { dragging_ = dragging; }
  /// Frames started so far (shown, cancelled or failed): what tests count renders by.
  int started() const { return started_; }

private:
  static Scheduled run(const Job& job, ProgressReporter& token, bool coarse) {
    const auto begin = std::chrono::steady_clock::now();
    Scheduled s{job(token), coarse, 0};
    s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    return s;
  }
  void start(bool coarse) {
    Job job = makeJob_(coarse);
    if (!job) return;
    ++started_;
    discard_ = false;
    inFlightCoarse_ = coarse;
    token_ = std::make_shared<CancelToken>();
    watcher_.setFuture(QtConcurrent::run([job = std::move(job), token = token_, coarse]() -> std::shared_ptr<Scheduled> {
      try {
        return std::make_shared<Scheduled>(run(job, *token, coarse));
      } catch (const std::exception&) {
        return nullptr; // cancelled, or a state that cannot be drawn: the last frame stays
      }
    }));
  }
  void finished() {
    if (discard_) return; // cancelled, or overtaken by renderNow
    const std::shared_ptr<Scheduled> s = watcher_.result();
    const bool coarse = s && s->coarse;
    if (s) show_(std::move(*s));
    if (pending_) {
      pending_ = false;
      start(pendingCoarse_);
    } else if (coarse && !dragging_) {
      start(false); // idle again: the full frame
    }
  }

  std::function<Job(bool)> makeJob_;
  std::function<void(Scheduled&&)> show_;
  QFutureWatcher<std::shared_ptr<Scheduled>> watcher_;
  std::shared_ptr<CancelToken> token_;
  bool pending_ = false, pendingCoarse_ = false, inFlightCoarse_ = false, dragging_ = false, discard_ = false;
  int started_ = 0;
};

} // namespace tv
