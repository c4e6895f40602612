#include "PacsOptions.h"

#include "Core/Error.h"

namespace tv::cli {

std::set<std::string> pacsConnectionOptions() {
  return {"--host", "--port", "--called-aet", "--calling-aet", "--timeout"};
}

PacsConnection pacsConnection(const Arguments& args) {
  for (const char* required : {"--host", "--port", "--called-aet"})
    if (!args.value(required)) throw UsageError{std::string("the PACS needs ") + required};
  PacsConnection connection;
  connection.host = *args.value("--host");
  connection.port = int(args.integer("--port", 104, 1, 65535));
  connection.calledAet = *args.value("--called-aet");
  connection.callingAet = args.value("--calling-aet").value_or("TUMORVIS");
  connection.timeoutSeconds = int(args.integer("--timeout", 30, 1, 3600));
  try {
    validatePacsConnection(connection);
  } catch (const InputError& e) {
    throw UsageError{e.what()};
  }
  return connection;
}

} // namespace tv::cli
