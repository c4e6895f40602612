#pragma once
/// A reporter that asks to cancel from its `after`-th question on and counts the questions
/// (thread-safe: parallel builds poll from every worker), so a test can bound the work a
/// build did after the cancel in polls - work items - rather than in time.
#include "Core/Progress.h"

#include <atomic>

namespace tv::test {

class CountingCancel final : public ProgressReporter {
public:
  explicit CountingCancel(int after = 0) : after_(after) {}
  void report(double, const std::string&) override {}
  bool cancelRequested() const override { return asked_++ >= after_; }
  int asked() const { return asked_.load(); }

private:
  int after_;
  mutable std::atomic<int> asked_{0};
};

} // namespace tv::test
