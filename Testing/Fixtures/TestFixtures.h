#pragma once
/// Small synthetic inputs shared by the tests: temporary folders and volumes with known
/// geometry and voxel values.
#include "Core/Image.h"
#include "Core/Progress.h"

#include <functional>
#include <string>

namespace tv::test {

/// A fresh folder under the system temp folder, removed with everything in it.
class TempFolder {
public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

private:
  std::string path_;
};

/// A volume whose voxel (i, j, k) holds value(i, j, k).
ImageF makeVolume(const Geometry& geometry, const std::function<float(std::size_t, std::size_t, std::size_t)>& value);

/// Axis-aligned geometry with LPS identity direction.
Geometry makeGeometry(std::size_t nx, std::size_t ny, std::size_t nz, glm::dvec3 spacing = glm::dvec3(1.0),
                      glm::dvec3 origin = glm::dvec3(0.0), glm::dmat3 direction = glm::dmat3(1.0));

/// Rotation by `degrees` about a unit `axis`.
glm::dmat3 rotation(double degrees, glm::dvec3 axis);

/// Runs a shell command; returns its exit status, stdout and stderr.
struct CommandResult {
  int status = -1;
  std::string out, err;
};
CommandResult runCommand(const std::string& command);

std::size_t lineCount(const std::string& text);

/// The message of the tv::InputError `action` throws, "" when it throws none.
std::string inputErrorOf(const std::function<void()>& action);

/// A reporter that asks to cancel from its `after`-th question on.
class CancelAfter final : public ProgressReporter {
public:
  explicit CancelAfter(int after = 0) : after_(after) {}
  void report(double, const std::string&) override {}
  bool cancelRequested() const override { return asked_++ >= after_; }

private:
  int after_;
  mutable int asked_ = 0;
};

} // namespace tv::test
