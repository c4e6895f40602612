// tumorvis-light: the commands that need only the loaders and the NIfTI writer (`info`,
// `convert`, `--version`), linked with --as-needed: 36 shared libraries instead of the full
// command line's 101 (no VTK, no HDF5 with its curl/TLS chain). `tumorvis` (FrontEnd.cpp)
// execs it for those commands.
#include "CommandLine.h"
#include "Commands.h"

namespace {

void declareLight(tv::cli::CommandTable& table) {
  tv::cli::addInfoCommand(table);
  tv::cli::addConvertCommand(table);
}

} // namespace

int main(int argc, char** argv) { return tv::cli::runCommandLine(argc, argv, declareLight); }
