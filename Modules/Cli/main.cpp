// tumorvis-full: the whole command line of Tumorvis, one file per command (Command*.cpp),
// declared on one CLI11 table (CommandTable.h). Users run `tumorvis` (FrontEnd.cpp), which
// execs this executable for every command line but info's, convert's and --version's.
#include "CommandLine.h"
#include "Commands.h"

namespace {

void declareAll(tv::cli::CommandTable& table) {
  tv::cli::addInfoCommand(table);
  tv::cli::addConvertCommand(table);
  tv::cli::addSampleDataCommand(table);
  tv::cli::addRegisterCommand(table);
  tv::cli::addIndexCommand(table);
  tv::cli::addStatsCommand(table);
  tv::cli::addEllipsoidsCommand(table);
  tv::cli::addSkeletonCommand(table);
  tv::cli::addChangeCommand(table);
  tv::cli::addRenderCommand(table);
  tv::cli::addCompareCommand(table);
  tv::cli::addSliceCommand(table);
  tv::cli::addStudyCommands(table);
  tv::cli::addSegCommands(table);
  tv::cli::addPacsCommands(table);
  tv::cli::addBenchCommands(table);
}

} // namespace

int main(int argc, char** argv) { return tv::cli::runCommandLine(argc, argv, declareAll); }
