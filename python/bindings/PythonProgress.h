#pragma once
/// The Logic progress interface seen from Python: long work runs with the GIL released and
/// reports through a PythonProgress, which now and then (at most every 50 ms, on the thread
/// that started the work) takes the GIL back briefly to call the optional callback
/// `callback(fraction, stage)` and to poll PyErr_CheckSignals, so Ctrl-C (KeyboardInterrupt)
/// or an exception raised by the callback cancels the work through the cancel token, and the
/// caller gets that Python exception once Logic has stopped.
#include "Core/Progress.h"

#include <pybind11/pybind11.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

namespace tv::python {

namespace py = pybind11;

class PythonProgress final : public ProgressReporter {
public:
  /// `callback`: None or a callable(fraction: float, stage: str).
  explicit PythonProgress(py::object callback);
  ~PythonProgress() override;
  void report(double fraction, const std::string& stage) override;
  bool cancelRequested() const override;
  /// When a Python exception (KeyboardInterrupt, the callback's) stopped the work: raise it.
  void rethrowPythonError();

private:
  /// Calls back / checks signals when due; never throws (Logic may call from anywhere).
  void poll(const double* fraction, const std::string* stage) const;

  py::object callback_;
  std::thread::id owner_;
  mutable std::chrono::steady_clock::time_point lastSignalCheck_, lastCallback_;
  mutable std::optional<py::error_already_set> error_;
  mutable bool polling_ = false;
};

/// Runs `work(progress)` (returning a value) with the GIL released; tv::Cancelled caused by
/// Python (Ctrl-C, an exception of the callback) comes back as that Python exception, as does
/// a Ctrl-C that came too late to stop the work.
template <typename Work>
auto withProgress(const py::object& callback, Work&& work) {
  PythonProgress progress(callback);
  try {
    auto result = [&] {
      py::gil_scoped_release release;
      return work(static_cast<ProgressReporter&>(progress));
    }();
    progress.rethrowPythonError();
    return result;
  } catch (const Cancelled&) {
    progress.rethrowPythonError();
    throw;
  }
}

} // namespace tv::python
