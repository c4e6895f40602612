#pragma once
/// The connection options every PACS command shares (`pacs echo|find|get|store`, `study
/// import --from-pacs`): --host H --port P --called-aet AET [--calling-aet TUMORVIS] [--timeout S].
#include "OptionDeclarations.h"

#include "Pacs/PacsConnection.h"

#include <optional>
#include <string>

namespace tv::cli {

struct PacsConnectionOptions {
  std::optional<std::string> host, calledAet;
  std::optional<int> port;
  std::string callingAet = "TUMORVIS";
  int timeoutSeconds = 30;
};

/// Declares the five options on `command`; `required`: --host, --port and --called-aet must be
/// given (the `pacs` commands), else only when the command needs the PACS (checked by
/// pacsConnection).
void declarePacsConnection(CLI::App& command, PacsConnectionOptions& options, bool required);
/// The connection; UsageError when --host, --port or --called-aet is missing or a value is out
/// of range (port 1..65535, timeout 1..3600 s, AE titles 1..16).
PacsConnection pacsConnection(const PacsConnectionOptions& options);

} // namespace tv::cli
