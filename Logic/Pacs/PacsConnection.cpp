#include "Pacs/PacsConnection.h"

#include "Core/Error.h"

#include <cstdlib>
#include <mutex>
#include <utility>

namespace tv {

void validatePacsConnection(const PacsConnection& c) {
  if (c.host.empty()) throw InputError("--host", "the PACS host is empty");
  if (c.port < 1 || c.port > 65535) throw InputError("--port", "must be within 1..65535");
  if (c.timeoutSeconds < 1 || c.timeoutSeconds > 3600) throw InputError("--timeout", "must be within 1..3600 s");
  for (const auto& [option, aet] : {std::pair<std::string, std::string>{"--called-aet", c.calledAet},
                                    {"--calling-aet", c.callingAet}}) {
    if (aet.empty() || aet.size() > 16) throw InputError(option, "an AE title has 1 to 16 characters, not '" + aet + "'");
    for (unsigned char ch : aet)
      if (ch < 0x20 || ch > 0x7e || ch == '\\') throw InputError(option, "an AE title is printable ASCII without '\\'");
  }
}

void disableNagleForDicom() {
  static std::once_flag once;
  std::call_once(once, [] { ::setenv("TCP_NODELAY", "1", /*overwrite=*/0); });
}

} // namespace tv
