#pragma once
/// Errors of Tumorvis. InputError is bad input (a file, a folder, a parameter): its message
/// is one line "SUBJECT: PROBLEM" naming what was wrong. The CLI exits 2 on it.
#include <stdexcept>
#include <string>

namespace tv {

class InputError : public std::runtime_error {
public:
  InputError(const std::string& subject, const std::string& problem)
      : std::runtime_error(subject.empty() ? problem : subject + ": " + problem),
        subject_(subject), problem_(problem) {}
  const std::string& subject() const { return subject_; }
  const std::string& problem() const { return problem_; }

private:
  std::string subject_;
  std::string problem_;
};

/// Thrown when the user cancelled a long operation through its ProgressReporter.
class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace tv
