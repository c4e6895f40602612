#include "PythonProgress.h"

namespace tv::python {

namespace {
constexpr std::chrono::milliseconds kPollInterval{50};
}

PythonProgress::PythonProgress(py::object callback)
    : callback_(std::move(callback)), owner_(std::this_thread::get_id()), lastSignalCheck_(std::chrono::steady_clock::now()),
      lastCallback_(lastSignalCheck_ - kPollInterval) {}

PythonProgress::~PythonProgress() {
  // The callback and a stored error are Python objects: release them with the GIL held
  // (the destructor runs after withProgress took it back).
  callback_ = py::object();
  error_.reset();
}

void PythonProgress::report(double fraction, const std::string& stage) { poll(&fraction, &stage); }

bool PythonProgress::cancelRequested() const {
  poll(nullptr, nullptr);
  return ProgressReporter::cancelRequested();
}

void PythonProgress::poll(const double* fraction, const std::string* stage) const {
  if (std::this_thread::get_id() != owner_ || polling_ || ProgressReporter::cancelRequested()) return;
  const auto now = std::chrono::steady_clock::now();
  // The callback has its own clock: a cancel poll just before a report must not swallow it.
  const bool callback = fraction && !callback_.is_none() && (now - lastCallback_ >= kPollInterval || *fraction >= 1.0);
  const bool signals = now - lastSignalCheck_ >= kPollInterval;
  if (!callback && !signals) return;
  polling_ = true; // a callback that itself runs Logic must not re-enter
  py::gil_scoped_acquire gil;
  auto self = const_cast<PythonProgress*>(this);
  lastSignalCheck_ = now;
  if (PyErr_CheckSignals() != 0) {
    error_.emplace();
    self->requestCancel();
  } else if (callback) {
    lastCallback_ = now;
    try {
      callback_(*fraction, *stage);
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      self->requestCancel();
    }
  }
  polling_ = false;
}

void PythonProgress::rethrowPythonError() {
  if (error_) {
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }
}

} // namespace tv::python
