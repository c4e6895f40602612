// tumorvis: the command-line face of Tumorvis. One file per command (Command*.cpp), declared
// on one CLI11 table (CommandTable.h); this file maps what they throw to the exit status.
#include "Arguments.h"
#include "Commands.h"

#include "Core/Error.h"
#include "Core/ErrorText.h"

#include <cstdio>
#include <exception>
#include <string>

using tv::oneLine;
using tv::withoutSourceLocation;

int main(int argc, char** argv) {
  tv::cli::CommandTable table;
  try {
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
    return table.run(argc, argv);
  } catch (const tv::cli::UsageError& e) {
    const std::string command = table.chosenPath();
    std::fprintf(stderr, "tumorvis: %s (see tumorvis %s--help)\n", oneLine(e.message).c_str(),
                 command.empty() ? "" : (command + " ").c_str());
    return 2;
  } catch (const tv::InputError& e) {
    std::fprintf(stderr, "tumorvis: error: %s\n", oneLine(withoutSourceLocation(e.what())).c_str());
    return 2;
  } catch (const tv::cli::CancelledKeeping& e) {
    std::fprintf(stderr, "\ntumorvis: cancelled; %s\n", oneLine(e.kept).c_str());
    return 130;
  } catch (const tv::Cancelled&) {
    std::fprintf(stderr, "\ntumorvis: cancelled; no output written\n");
    return 130;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tumorvis: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumorvis: internal error: %s\n", oneLine(withoutSourceLocation(e.what())).c_str());
    return 1;
  }
}
