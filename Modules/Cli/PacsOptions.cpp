#include "PacsOptions.h"

#include "Core/Error.h"

namespace tv::cli {

void declarePacsConnection(CLI::App& command, PacsConnectionOptions& o, bool required) {
  CLI::Option* host = addText(command, "--host", "H", o.host, "the PACS's host name or address");
  CLI::Option* port = addInteger(command, "--port", "P", o.port, 1, 65535, "the PACS's port");
  CLI::Option* called = addText(command, "--called-aet", "AET", o.calledAet, "the PACS's AE title");
  addText(command, "--calling-aet", "AET", o.callingAet, "our AE title");
  addInteger(command, "--timeout", "S", o.timeoutSeconds, 1, 3600, "seconds to wait for the PACS");
  if (required)
    for (CLI::Option* option : {host, port, called}) option->required();
}

PacsConnection pacsConnection(const PacsConnectionOptions& o) {
  if (!o.host) throw UsageError{"the PACS needs --host"};
  if (!o.port) throw UsageError{"the PACS needs --port"};
  if (!o.calledAet) throw UsageError{"the PACS needs --called-aet"};
  PacsConnection connection;
  connection.host = *o.host;
  connection.port = *o.port;
  connection.calledAet = *o.calledAet;
  connection.callingAet = o.callingAet;
  connection.timeoutSeconds = o.timeoutSeconds;
  try {
    validatePacsConnection(connection);
  } catch (const InputError& e) {
    throw UsageError{e.what()};
  }
  return connection;
}

} // namespace tv::cli
