#pragma once
/// The connection options every PACS command shares (`pacs echo|find|get|store`, `study
/// import --from-pacs`): --host H --port P --called-aet AET [--calling-aet TUMORVIS] [--timeout S].
#include "Arguments.h"

#include "Pacs/PacsConnection.h"

#include <set>
#include <string>

namespace tv::cli {

/// The valued options above, to merge into a command's own.
std::set<std::string> pacsConnectionOptions();
/// The connection from the command line; UsageError when --host, --port or --called-aet is
/// missing or a value is out of range (port 1..65535, timeout 1..3600 s, AE titles 1..16).
PacsConnection pacsConnection(const Arguments& args);

} // namespace tv::cli
