// tumorvis: the command users run, a dispatcher that links nothing but the C++ runtime and
// execs, with the same arguments, tumorvis-light (LightMain.cpp: `info`, `convert`,
// `--version`) or tumorvis-full (main.cpp: every command, `--help` and `help` included).
// Why: the full command line links VTK, the registration's ITK modules and HDF5 with its
// curl/TLS chain, about 100 shared libraries that cost 0.1 s CPU and ~40 MB peak RSS in the
// dynamic loader before main (perf record: 24 % of a `convert` in ld.so); the light one loads
// 36. This dispatcher itself starts in about a millisecond, so neither path waits for the
// other's libraries (a signal right after the start still finds the command's handlers).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

/// True for the light executable's command lines: a light command (`tumorvis convert --help`
/// too) or only the version.
bool isLight(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  return first == "info" || first == "convert" || (argc == 2 && first == "--version");
}

/// `name` next to this executable (the build tree) or in PREFIX/libexec (the installed tree,
/// where this one is PREFIX/bin/tumorvis). Empty when neither exists.
std::string sibling(const std::string& name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec); // Linux; C++17 has no portable way
  if (ec) return {};
  for (const fs::path& candidate : {exe.parent_path() / name, exe.parent_path().parent_path() / "libexec" / name})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  return {};
}

} // namespace

int main(int argc, char** argv) {
  const std::string name = isLight(argc, argv) ? "tumorvis-light" : "tumorvis-full";
  const std::string path = sibling(name);
  if (path.empty()) {
    std::fprintf(stderr, "tumorvis: internal error: %s is missing next to this executable and in ../libexec: reinstall Tumorvis\n",
                 name.c_str());
    return 1;
  }
  execv(path.c_str(), argv); // argv[0] stays the user's `tumorvis`: the messages name that
  std::fprintf(stderr, "tumorvis: internal error: cannot run %s: %s\n", path.c_str(), std::strerror(errno));
  return 1;
}
