#pragma once
/// Writes an output file or folder atomically: the caller writes to temporaryPath(), then
/// commit() renames it into place. If commit() is never reached (error, Ctrl-C) the
/// temporary is removed, so nothing half-written is left and an older file stays intact.
#include <string>

namespace tv {

class PendingFile {
public:
  explicit PendingFile(const std::string& finalPath);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  /// Same folder and same extension (.nii.gz, .png ...) as the final path, so writers that
  /// pick a format by extension pick the right one.
  const std::string& temporaryPath() const { return temporary_; }
  void commit();

private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

} // namespace tv
