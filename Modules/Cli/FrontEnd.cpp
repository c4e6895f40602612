// tumorvis: the command users run. It runs the commands that need only the loaders and the
// NIfTI writer itself (`info`, `convert`, `--version`) and execs the full command line
// (tumorvis-full, main.cpp) with the same arguments for everything else, `--help` included.
// Why two executables: the full one links VTK, all of ITK's and DCMTK's libraries used and HDF5
// with its curl/TLS chain, about 100 shared libraries that cost 0.1 s CPU and ~40 MB peak RSS
// in the dynamic loader before main (perf record: 24 % of a `convert` in ld.so); this one is
// linked with --as-needed and loads only what the loaders use, so `convert` starts like dcm2niix.
#include "CommandLine.h"
#include "Commands.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

void declareLight(tv::cli::CommandTable& table) {
  tv::cli::addInfoCommand(table);
  tv::cli::addConvertCommand(table);
}

/// True when this executable runs the command line itself: it names a light command (declared
/// above; `tumorvis convert --help` too) or asks only for the version.
bool runsHere(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  return first == "info" || first == "convert" || (argc == 2 && first == "--version");
}

/// The full command line: next to this executable (the build tree) or in PREFIX/libexec (the
/// installed tree, where this one is PREFIX/bin/tumorvis). Empty when neither exists.
std::string fullCommandLine() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec); // Linux; C++17 has no portable way
  if (ec) return {};
  for (const fs::path& candidate : {exe.parent_path() / "tumorvis-full", exe.parent_path().parent_path() / "libexec" / "tumorvis-full"})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  return {};
}

} // namespace

int main(int argc, char** argv) {
  if (runsHere(argc, argv)) return tv::cli::runCommandLine(argc, argv, declareLight);
  const std::string full = fullCommandLine();
  if (full.empty()) {
    std::fprintf(stderr, "tumorvis: internal error: tumorvis-full (the commands other than info and convert) is missing next to "
                         "this executable and in ../libexec: reinstall Tumorvis\n");
    return 1;
  }
  execv(full.c_str(), argv); // argv[0] stays the user's `tumorvis`: the messages name that
  std::fprintf(stderr, "tumorvis: internal error: cannot run %s: %s\n", full.c_str(), std::strerror(errno));
  return 1;
}
