#include "Core/PendingFolder.h"

#include "Core/Error.h"

#include <algorithm>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tv {

std::vector<std::string> listFolderEntries(const std::string& folder) {
  std::vector<std::string> entries;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec), end; !ec && it != end;
       it.increment(ec))
    entries.push_back(it->path().lexically_relative(folder).generic_string());
  if (ec) throw InputError(folder, "cannot list (" + ec.message() + ")");
  std::sort(entries.begin(), entries.end());
  return entries;
}

void checkFolderHoldsOnly(const std::string& folder, const std::set<std::string>& ownedEntries) {
  std::set<std::string> allowed = ownedEntries;
  for (const std::string& entry : ownedEntries)
    for (fs::path p = fs::path(entry).parent_path(); !p.empty(); p = p.parent_path()) allowed.insert(p.generic_string());
  for (const std::string& entry : listFolderEntries(folder))
    if (!allowed.count(entry))
      throw InputError(folder, "holds " + entry + ", which Tumorvis did not write; refusing to replace the folder");
}

namespace {
/// "study/" names the folder "study".
fs::path folderPath(const std::string& path) {
  fs::path p = fs::absolute(path).lexically_normal();
  return p.has_filename() ? p : p.parent_path();
}
} // namespace

void checkOutputFolder(const std::string& path) {
  const fs::path p = folderPath(path);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_directory(fs::symlink_status(p, ec)))
    throw InputError(path, "exists and is not a folder; refusing to replace it");
  if (!fs::is_directory(p.parent_path(), ec)) throw InputError(path, "parent folder does not exist");
  if (::access(p.parent_path().c_str(), W_OK | X_OK) != 0)
    throw InputError(path, "permission denied (parent folder is not writable)");
}

PendingFolder::PendingFolder(const std::string& finalPath) {
  checkOutputFolder(finalPath);
  const fs::path p = folderPath(finalPath);
  final_ = p.string();
  std::error_code ec;
  temporary_ = (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()))).string();
  if (!fs::create_directory(temporary_, ec))
    throw InputError(temporary_, ec ? "cannot create (" + ec.message() + ")" : "already exists (left by another run?)");
}

PendingFolder::~PendingFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec); // created by the constructor, filled only by our writer
}

std::optional<std::string> PendingFolder::commit(const std::set<std::string>& ownedEntries) {
  std::error_code ec;
  const bool replacing = fs::exists(fs::symlink_status(final_, ec));
  if (!replacing) {
    fs::rename(temporary_, final_, ec);
    if (ec) throw InputError(final_, "cannot move output into place (" + ec.message() + ")");
    committed_ = true;
    return std::nullopt;
  }
  checkFolderHoldsOnly(final_, ownedEntries);
  const std::string aside = (fs::path(final_).parent_path() / ("." + fs::path(final_).filename().string() + ".old-" +
                                                               std::to_string(getpid()))).string();
  fs::rename(final_, aside, ec);
  if (ec) throw InputError(final_, "cannot move the old folder aside (" + ec.message() + ")");
  fs::rename(temporary_, final_, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, final_, back);
    throw InputError(final_, "cannot move output into place (" + ec.message() + ")");
  }
  committed_ = true;
  // Delete exactly what the old folder's writer owned: files and links first, then the
  // folders on the way to them, deepest first (fs::remove leaves a non-empty one alone).
  std::vector<std::string> folders;
  for (const std::string& entry : ownedEntries) {
    const fs::path path = fs::path(aside) / entry;
    if (fs::is_directory(fs::symlink_status(path, ec))) folders.push_back(entry);
    else fs::remove(path, ec);
    for (fs::path p = fs::path(entry).parent_path(); !p.empty(); p = p.parent_path()) folders.push_back(p.generic_string());
  }
  std::sort(folders.begin(), folders.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& folder : folders) fs::remove(fs::path(aside) / folder, ec);
  if (fs::remove(aside, ec)) return std::nullopt;
  return aside;
}

} // namespace tv
