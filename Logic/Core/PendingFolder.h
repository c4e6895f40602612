#pragma once
/// Writes an output folder atomically (a study folder): the caller fills temporaryPath(),
/// then commit() moves it into place. Without commit() (error, Ctrl-C) the temporary is
/// removed and an older folder stays as it was.
///
/// An existing folder at the final path is replaced only when it holds nothing but the
/// entries its writer listed (`ownedEntries`, paths relative to the folder, e.g. the
/// `files` list of a study.json): those are removed, anything else is never touched.
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tv {

/// Every file, link and folder under `folder`, relative to it ("tp1/T1/0001.dcm", "tp1/T1",
/// "tp1"), sorted; links are listed, never followed.
std::vector<std::string> listFolderEntries(const std::string& folder);

/// Throws InputError naming the first entry of `folder` that is neither in `ownedEntries`
/// nor a folder on the way to one of them ("holds FILE that Tumorvis did not write").
void checkFolderHoldsOnly(const std::string& folder, const std::set<std::string>& ownedEntries);

/// Throws InputError naming `path` unless it can be an output folder: its parent folder exists
/// and is writable, and `path` is a folder or nothing. Commands call it before any work.
void checkOutputFolder(const std::string& path);

class PendingFolder {
public:
  /// Checks `finalPath` with checkOutputFolder, then creates a fresh temporary folder beside it.
  explicit PendingFolder(const std::string& finalPath);
  ~PendingFolder();
  PendingFolder(const PendingFolder&) = delete;
  PendingFolder& operator=(const PendingFolder&) = delete;

  const std::string& temporaryPath() const { return temporary_; }

  /// Moves the temporary into place. A folder already there must hold only `ownedEntries`
  /// (checked again here); it is moved aside, the new folder renamed into its place, and
  /// then exactly the owned entries are deleted from the old one. Returns the path of the
  /// moved-aside folder if something appeared in it meanwhile and was therefore kept.
  std::optional<std::string> commit(const std::set<std::string>& ownedEntries = {});

private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

} // namespace tv
