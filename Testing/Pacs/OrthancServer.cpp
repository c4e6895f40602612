#include "Pacs/OrthancServer.h"

#include "Pacs/PacsQuery.h"

#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <csignal>
#include <netinet/in.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace tv::test {

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0; // the kernel picks a free one
  socklen_t size = sizeof address;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
    throw std::runtime_error("no free TCP port");
  ::close(fd);
  return ntohs(address.sin_port);
}

OrthancServer::OrthancServer(const std::string& folder, const std::string& aeTitle, const std::string& clientAet,
                             int clientMovePort)
    : folder_(folder), aeTitle_(aeTitle), clientAet_(clientAet), dicomPort_(freePort()), httpPort_(freePort()) {
  const nlohmann::json modality = {{"AET", clientAet}, {"Host", "127.0.0.1"}, {"Port", clientMovePort},
                                   {"AllowEcho", true}, {"AllowFind", true}, {"AllowGet", true},
                                   {"AllowMove", true}, {"AllowStore", true}};
  const nlohmann::json config = {
      {"Name", "tumorvis-test"},
      {"StorageDirectory", folder + "/storage"},
      {"IndexDirectory", folder + "/storage"},
      {"Plugins", nlohmann::json::array()},
      {"HttpServerEnabled", true},
      {"HttpPort", httpPort_},
      {"RemoteAccessAllowed", false},
      {"AuthenticationEnabled", false},
      {"DicomServerEnabled", true},
      {"DicomAet", aeTitle},
      {"DicomPort", dicomPort_},
      {"DicomCheckCalledAet", true},     // a wrong called AE title is rejected, as a hospital PACS does
      {"DicomAlwaysAllowEcho", false},   // only the AE titles below
      {"DicomAlwaysAllowStore", false},
      {"DicomCheckModalityHost", true},
      {"DicomModalities", {{"tumorvis", modality}}},
      {"StorageCompression", false},
      {"SaveJobs", false},
      {"StableAge", 1}};
  std::ofstream(folder + "/config.json") << config.dump(2);
}

OrthancServer::~OrthancServer() { stop(); }

std::string OrthancServer::cliOptions(int timeoutSeconds) const {
  return "--host 127.0.0.1 --port " + std::to_string(dicomPort_) + " --called-aet " + aeTitle_ + " --calling-aet " +
         clientAet_ + " --timeout " + std::to_string(timeoutSeconds);
}

void OrthancServer::start() {
  if (pid_ > 0) return;
  const std::string config = folder_ + "/config.json", log = folder_ + "/orthanc.log";
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot fork Orthanc");
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL); // dies with the test, whatever kills the test
    if (::getppid() != parent) ::_exit(127);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::setenv("TCP_NODELAY", "1", 1); // Orthanc's DCMTK, too, waits for delayed ACKs otherwise
    ::execlp("Orthanc", "Orthanc", config.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  pid_ = pid;
  PacsConnection connection{"127.0.0.1", dicomPort_, aeTitle_, clientAet_, 2};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      break;
    }
    try {
      echoPacs(connection);
      return;
    } catch (const std::exception&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  stop(true);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  throw std::runtime_error("Orthanc did not answer C-ECHO within 30 s; log: " + all.substr(all.size() > 2000 ? all.size() - 2000 : 0));
}

void OrthancServer::stop(bool hard) {
  if (pid_ <= 0) return;
  ::kill(pid_, hard ? SIGKILL : SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int status = 0;
  while (::waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pid_ = -1;
}

} // namespace tv::test
