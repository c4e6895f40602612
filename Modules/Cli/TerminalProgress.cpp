#include "TerminalProgress.h"

#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace tv::cli {

namespace {
volatile std::sig_atomic_t interrupted = 0;
void onInterrupt(int) { interrupted = 1; }
} // namespace

TerminalProgress::TerminalProgress() : terminal_(isatty(STDERR_FILENO) != 0) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

TerminalProgress::~TerminalProgress() {
  if (terminal_ && lastPercent_ >= 0) std::fprintf(stderr, "\r\033[K");
}

bool TerminalProgress::cancelRequested() const { return interrupted != 0 || ProgressReporter::cancelRequested(); }

void TerminalProgress::report(double fraction, const std::string& stage) {
  if (!terminal_) return;
  const int percent = int(fraction * 100.0 + 0.5);
  const auto now = std::chrono::steady_clock::now();
  if (stage == lastStage_ && percent == lastPercent_) return;
  if (stage == lastStage_ && now - lastDraw_ < std::chrono::milliseconds(100) && percent < 100) return;
  std::fprintf(stderr, "\r\033[K%s %3d%%", stage.c_str(), percent);
  std::fflush(stderr);
  lastStage_ = stage;
  lastPercent_ = percent;
  lastDraw_ = now;
}

} // namespace tv::cli
