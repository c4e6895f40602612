#pragma once
/// The one entry point of both CLI executables (FrontEnd.cpp: `tumorvis`, main.cpp: the full
/// command line it execs): declares the commands on a table, runs the one the command line
/// names and maps what it throws to the exit status and a one-line message on stderr
/// (0 success, 2 bad input or usage, 1 internal error, 130 cancelled).
#include "CommandTable.h"

namespace tv::cli {

int runCommandLine(int argc, char** argv, void (*declareCommands)(CommandTable&));

} // namespace tv::cli
