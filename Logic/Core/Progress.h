#pragma once
/// One interface for long work to report progress and to learn that it should stop.
/// Work calls step() now and then; step() throws tv::Cancelled once cancel was requested.
#include "Core/Error.h"

#include <atomic>
#include <string>

namespace tv {

class ProgressReporter {
public:
  virtual ~ProgressReporter() = default;
  /// fraction in [0, 1] of the stage named by `stage`.
  virtual void report(double fraction, const std::string& stage) = 0;
  virtual bool cancelRequested() const { return cancel_.load(); }
  void requestCancel() { cancel_.store(true); }

  void step(double fraction, const std::string& stage) {
    if (cancelRequested()) throw Cancelled();
    report(fraction, stage);
  }

private:
  std::atomic<bool> cancel_{false};
};

/// The one cancellation token: reports nowhere and stops the work once requestCancel() is
/// called (from any thread). Whoever starts work on another thread keeps one to cancel it
/// (the GUI's render scheduler, the panels' loaders).
class CancelToken final : public ProgressReporter {
public:
  void report(double, const std::string&) override {}
};

/// Cancel for parallel loops (TBB): the first "yes" of the reporter is remembered, so each
/// worker asks once per item until then and never again after it; a worker that returns early
/// on stop() leaves its item undone, and the caller throws after the loop (throwIfStopped).
/// Reporters that poll only on their own thread (Python's) still see the item that thread runs.
class CancelLatch {
public:
  explicit CancelLatch(ProgressReporter& progress) : progress_(progress) {}
  bool stop() {
    if (stopped_.load(std::memory_order_relaxed)) return true;
    if (!progress_.cancelRequested()) return false;
    stopped_.store(true);
    return true;
  }
  void throwIfStopped() {
    if (stop()) throw Cancelled();
  }

private:
  ProgressReporter& progress_;
  std::atomic<bool> stopped_{false};
};

/// Reports nowhere and is never cancelled; used where the caller passes no reporter.
inline ProgressReporter& silentProgress() {
  static thread_local CancelToken silent;
  return silent;
}

} // namespace tv
