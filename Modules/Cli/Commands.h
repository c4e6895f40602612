#pragma once
/// One file per command (Command*.cpp): each declares its command(s) on the table — its
/// options struct, the options bound to it, and its run, which returns the exit code and
/// throws tv::InputError / UsageError for bad input (exit 2).
#include "CommandTable.h"
#include "OptionDeclarations.h"

#include <string>
#include <vector>

namespace tv::cli {

/// In the order the help lists them.
void addInfoCommand(CommandTable& table);
void addConvertCommand(CommandTable& table);
void addSampleDataCommand(CommandTable& table);
void addRegisterCommand(CommandTable& table);
void addIndexCommand(CommandTable& table);
void addStatsCommand(CommandTable& table);
void addEllipsoidsCommand(CommandTable& table);
void addSkeletonCommand(CommandTable& table);
void addChangeCommand(CommandTable& table);
void addRenderCommand(CommandTable& table);
void addCompareCommand(CommandTable& table);
void addSliceCommand(CommandTable& table);
void addStudyCommands(CommandTable& table);
void addSegCommands(CommandTable& table);
void addPacsCommands(CommandTable& table);
void addBenchCommands(CommandTable& table);

/// The illumination models' names from the models table (Rendering/Illumination/Models.h), in
/// its order: `render --model` takes them all, `bench accuracy --models` all but auto.
std::vector<std::string> illuminationModelNames(bool withAuto);

} // namespace tv::cli
