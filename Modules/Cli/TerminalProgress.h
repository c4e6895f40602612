#pragma once
/// The CLI's progress line: on a terminal, one line "stage  42%" redrawn on stderr; off a
/// terminal, nothing. Ctrl-C requests cancellation instead of killing the process, so
/// outputs written through PendingFile are removed and nothing half-written stays.
#include "Core/Progress.h"

#include <chrono>
#include <string>

namespace tv::cli {

class TerminalProgress final : public ProgressReporter {
public:
  TerminalProgress();
  ~TerminalProgress() override;
  void report(double fraction, const std::string& stage) override;
  bool cancelRequested() const override;

private:
  bool terminal_;
  std::string lastStage_;
  int lastPercent_ = -1;
  std::chrono::steady_clock::time_point lastDraw_;
};

} // namespace tv::cli
