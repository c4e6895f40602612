#pragma once
/// Writes an output file atomically: the caller writes to temporaryPath(), then commit()
/// renames it over the final path. If commit() is never reached (error, Ctrl-C) the
/// temporary is removed, so nothing half-written is left and an older file stays intact.
/// Nothing but the temporary and, at commit, a regular file at the final path is ever
/// replaced: a folder there is refused, never removed.
#include <string>

namespace tv {
class ProgressReporter;
}

namespace tv {

/// Throws InputError naming `path` unless it can be an output file: not empty, not ending
/// in '/', not an existing folder (or a link to one), its folder exists and is writable,
/// and an existing entry there is a regular file. Commands call it on every output path
/// before any work, so a bad path costs nothing and deletes nothing.
void checkOutputFile(const std::string& path);

class PendingFile {
public:
  /// Checks `finalPath` with checkOutputFile.
  explicit PendingFile(const std::string& finalPath);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  /// Same folder and same extension (.nii.gz, .png ...) as the final path, so writers that
  /// pick a format by extension pick the right one.
  const std::string& temporaryPath() const { return temporary_; }
  /// Renames the temporary over the final path (atomic over a regular file); refuses, and
  /// keeps both untouched, when a folder has appeared at the final path meanwhile.
  /// With `cancel`: a cancel requested by then (while the file was being written) throws
  /// tv::Cancelled instead and the temporary is removed - the rename is the last point at
  /// which "no output written" can still be made true; after it, the file counts as written.
  /// Test hook: TUMORVIS_TEST_COMMIT_DELAY_MS=N waits N ms before that check, as a slow
  /// disk finishing the write would (the CLI tests send SIGINT inside that window).
  void commit(const ProgressReporter* cancel = nullptr);

private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

} // namespace tv
