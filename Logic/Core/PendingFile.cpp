#include "Core/PendingFile.h"

#include "Core/Error.h"

#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tv {

PendingFile::PendingFile(const std::string& finalPath) : final_(finalPath) {
  const fs::path p(finalPath);
  std::string name = p.filename().string();
  // Keep a compound extension such as ".nii.gz" at the end of the temporary name.
  const std::size_t dot = name.find('.', 1);
  const std::string stem = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string extension = dot == std::string::npos ? "" : name.substr(dot);
  temporary_ = (p.parent_path() / ("." + stem + ".partial-" + std::to_string(getpid()) + extension)).string();
  std::error_code ec;
  if (!p.parent_path().empty() && !fs::is_directory(p.parent_path(), ec))
    throw InputError(finalPath, "output folder does not exist");
}

PendingFile::~PendingFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
}

void PendingFile::commit() {
  std::error_code ec;
  if (fs::is_directory(final_, ec)) fs::remove_all(final_, ec);
  fs::rename(temporary_, final_, ec);
  if (ec) throw InputError(final_, "cannot move output into place (" + ec.message() + ")");
  committed_ = true;
}

} // namespace tv
