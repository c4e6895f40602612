#pragma once
/// Where a PACS is and how long to wait for it. Only the host a user names is contacted;
/// every network step (TCP connect, association, each DIMSE message) is bounded by
/// `timeoutSeconds`.
#include <string>

namespace tv {

struct PacsConnection {
  std::string host;                     ///< name or address, e.g. 127.0.0.1
  int port = 104;
  std::string calledAet;                ///< the PACS's AE title
  std::string callingAet = "TUMORVIS";  ///< ours
  int timeoutSeconds = 30;

  /// "AET@host:port", as messages name the PACS.
  std::string label() const { return calledAet + "@" + host + ":" + std::to_string(port); }
};

/// Throws InputError unless host is non-empty, port in 1..65535, both AE titles 1..16
/// characters of printable ASCII without backslash, and the timeout 1..3600 s.
void validatePacsConnection(const PacsConnection& connection);

/// DCMTK 3.6.7 leaves Nagle's algorithm on unless the environment says TCP_NODELAY=1; with it
/// on, each DIMSE message waits for the peer's delayed ACK (about 100 ms per instance on
/// loopback, measured). Sets TCP_NODELAY=1 once per process unless the user set it.
void disableNagleForDicom();

} // namespace tv
