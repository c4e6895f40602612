#include "CommandLine.h"

#include "Arguments.h"

#include "Core/Error.h"
#include "Core/ErrorText.h"

#include <cstdio>
#include <exception>
#include <string>

namespace tv::cli {

int runCommandLine(int argc, char** argv, void (*declareCommands)(CommandTable&)) {
  CommandTable table;
  try {
    declareCommands(table);
    return table.run(argc, argv);
  } catch (const UsageError& e) {
    const std::string command = table.chosenPath();
    std::fprintf(stderr, "tumorvis: %s (see tumorvis %s--help)\n", oneLine(e.message).c_str(),
                 command.empty() ? "" : (command + " ").c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "tumorvis: error: %s\n", oneLine(withoutSourceLocation(e.what())).c_str());
    return 2;
  } catch (const CancelledKeeping& e) {
    std::fprintf(stderr, "\ntumorvis: cancelled; %s\n", oneLine(e.kept).c_str());
    return 130;
  } catch (const Cancelled&) {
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

} // namespace tv::cli
