#pragma once
/// The storage SCP a C-MOVE sends to: DCMTK's DcmSCP on `port` (all interfaces: the PACS
/// connects to it), answering C-ECHO and C-STORE, handing every received instance to
/// `onInstance`. It listens only from construction until finish() (or destruction): nothing
/// listens unless the user asked for a C-MOVE with --listen.
#include "Core/Progress.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdatset.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace tv {

class PacsMoveListener {
public:
  using Handler = std::function<Uint16(DcmDataset& instance, bool& keepGoing)>;
  /// Starts listening; throws InputError naming the port when it cannot be opened.
  PacsMoveListener(const std::string& aeTitle, int port, int timeoutSeconds, Handler onInstance);
  ~PacsMoveListener();
  PacsMoveListener(const PacsMoveListener&) = delete;
  PacsMoveListener& operator=(const PacsMoveListener&) = delete;

  /// Waits (bounded by the timeout) while fewer than `wanted` of the instances arrived, then
  /// stops listening.
  void finish(std::size_t wanted, const std::size_t& received, ProgressReporter& progress);

private:
  class Scp;
  std::unique_ptr<Scp> scp_;
  std::thread thread_;
  int timeoutSeconds_;
};

} // namespace tv
