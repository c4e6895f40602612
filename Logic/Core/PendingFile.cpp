#include "Core/PendingFile.h"

#include "Core/Error.h"
#include "Core/Progress.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tv {

void checkOutputFile(const std::string& path) {
  if (path.empty()) throw InputError("(empty output path)", "an output file name is needed");
  if (path.back() == '/') throw InputError(path, "is a folder name; give an output file name");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec); // follows links: a link to a folder is a folder
  if (fs::is_directory(status)) throw InputError(path, "is an existing folder; give an output file name");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(path, "exists and is not a regular file; refusing to replace it");
  const fs::path parent = fs::path(path).parent_path();
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  if (!fs::is_directory(folder, ec)) throw InputError(path, "output folder does not exist");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) throw InputError(path, "permission denied (output folder is not writable)");
}

PendingFile::PendingFile(const std::string& finalPath) : final_(finalPath) {
  checkOutputFile(finalPath);
  const fs::path p(finalPath);
  std::string name = p.filename().string();
  // Keep a compound extension such as ".nii.gz" at the end of the temporary name.
  const std::size_t dot = name.find('.', 1);
  const std::string stem = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string extension = dot == std::string::npos ? "" : name.substr(dot);
  temporary_ = (p.parent_path() / ("." + stem + ".partial-" + std::to_string(getpid()) + extension)).string();
}

PendingFile::~PendingFile() {
  if (committed_) return;
  std::error_code ec;
  // The temporary is ours; it is a file (a writer never makes a folder of it).
  if (!fs::is_directory(fs::symlink_status(temporary_, ec))) fs::remove(temporary_, ec);
}

void PendingFile::commit(const ProgressReporter* cancel) {
  if (const char* delay = std::getenv("TUMORVIS_TEST_COMMIT_DELAY_MS"))
    std::this_thread::sleep_for(std::chrono::milliseconds(std::clamp(std::atol(delay), 0L, 60000L)));
  if (cancel && cancel->cancelRequested()) throw Cancelled();
  std::error_code ec;
  if (fs::is_directory(fs::status(final_, ec)))
    throw InputError(final_, "is an existing folder; output not written");
  fs::rename(temporary_, final_, ec);
  if (ec) throw InputError(final_, "cannot move output into place (" + ec.message() + ")");
  committed_ = true;
}

} // namespace tv
