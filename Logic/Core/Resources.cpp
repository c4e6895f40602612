#include "Core/Resources.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace tv {

std::string resourcesFolder() {
  if (const char* env = std::getenv("TUMORVIS_RESOURCES_DIR"); env && *env) return env;
  std::error_code ec;
  // Linux: the running executable; C++17 has no portable way to ask.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "tumorvis" / "Resources";
    if (fs::is_directory(installed / "TransferFunctions", ec)) return installed.string();
  }
  return TUMORVIS_SOURCE_RESOURCES_DIR;
}

} // namespace tv
