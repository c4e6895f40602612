#pragma once
/// A real Orthanc PACS for tests, on 127.0.0.1 only: a config written into a temporary
/// folder (storage there too, DICOM and HTTP on free ports, remote access off, the called AE
/// title checked, the test's AE titles allowed echo/find/get/move/store), started as a child
/// process, waited for until it answers C-ECHO (bounded), and stopped by its process id —
/// in stop(), in the destructor, and (PR_SET_PDEATHSIG) when the test process dies, so no
/// Orthanc outlives a test run. The system's own Orthanc service, if any, is never used.
#include <string>

namespace tv::test {

class OrthancServer {
public:
  /// `folder` holds config.json, the storage and orthanc.log; it must exist.
  OrthancServer(const std::string& folder, const std::string& aeTitle, const std::string& clientAet,
                int clientMovePort);
  ~OrthancServer();
  OrthancServer(const OrthancServer&) = delete;
  OrthancServer& operator=(const OrthancServer&) = delete;

  /// Starts Orthanc (on the same ports and storage as before) and waits up to 30 s for a
  /// C-ECHO answer; throws std::runtime_error with the log's tail when it does not come.
  void start();
  /// SIGTERM, then SIGKILL after 10 s; `hard` kills at once (a PACS that dies mid-transfer).
  void stop(bool hard = false);
  bool running() const { return pid_ > 0; }

  int dicomPort() const { return dicomPort_; }
  const std::string& aeTitle() const { return aeTitle_; }
  /// "--host 127.0.0.1 --port P --called-aet AET --calling-aet CLIENT --timeout 5"
  std::string cliOptions(int timeoutSeconds = 5) const;

private:
  std::string folder_, aeTitle_, clientAet_;
  int dicomPort_ = 0, httpPort_ = 0;
  int pid_ = -1;
};

/// A TCP port on 127.0.0.1 that nothing listens on right now.
int freePort();

} // namespace tv::test
