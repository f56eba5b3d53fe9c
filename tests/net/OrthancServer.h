#pragma once
/// @file OrthancServer.h
/// @brief A real Orthanc (the Debian package) for the PACS tests: in the foreground on free
/// loopback ports, with a temporary configuration and storage folder, stopped (and its folder
/// removed) when the object goes. It answers C-FIND and C-GET only for the AE titles in
/// DicomModalities, and checks the called AE title.

#include "net/Pacs.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <csignal>
#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

extern char **environ;

namespace btv::test {

/// A port nothing listens on now (bound and released).
inline int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(s, reinterpret_cast<sockaddr *>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr *>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

/// Where Orthanc is installed ("" when it is not).
inline std::string orthancBinary() {
  for (const char *p : {"/usr/sbin/Orthanc", "/usr/bin/Orthanc"})
    if (std::filesystem::exists(p))
      return p;
  return {};
}

class OrthancServer {
public:
  static constexpr const char *kAeTitle = "ORTHANC";
  static constexpr const char *kOurAeTitle = "BTVIEW";

  OrthancServer() {
    char tmpl[] = "/tmp/btv-orthanc-XXXXXX";
    m_dir = ::mkdtemp(tmpl);
    m_dicomPort = freePort();
    m_httpPort = freePort();
    m_movePort = freePort();
    std::ofstream config(m_dir / "orthanc.json");
    config << "{\n"
           << "  \"Name\": \"btview-test\",\n"
           << "  \"StorageDirectory\": \"" << (m_dir / "db").string() << "\",\n"
           << "  \"IndexDirectory\": \"" << (m_dir / "db").string() << "\",\n"
           << "  \"HttpPort\": " << m_httpPort << ",\n"
           << "  \"DicomPort\": " << m_dicomPort << ",\n"
           << "  \"DicomAet\": \"" << kAeTitle << "\",\n"
           << "  \"DicomCheckCalledAet\": true,\n"
           << "  \"DicomModalities\": { \"btview\": [\"" << kOurAeTitle << "\", \"127.0.0.1\", "
           << m_movePort << "] },\n"
           << "  \"DicomAlwaysAllowEcho\": true,\n"
           << "  \"RemoteAccessAllowed\": false,\n"
           << "  \"AuthenticationEnabled\": false,\n"
           << "  \"Plugins\": []\n"
           << "}\n";
  }
  ~OrthancServer() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(m_dir, ec);
  }
  OrthancServer(const OrthancServer &) = delete;
  OrthancServer &operator=(const OrthancServer &) = delete;

  /// Starts it and waits (up to 30 s) until it answers a C-ECHO; false with the reason in
  /// `why` otherwise.
  bool start(std::string *why) {
    const std::string binary = orthancBinary();
    if (binary.empty()) {
      *why = "Orthanc is not installed (Debian package orthanc; scripts/deps.sh installs it)";
      return false;
    }
    const std::string config = (m_dir / "orthanc.json").string();
    const std::string log = "--logdir=" + m_dir.string();
    char *argv[] = {const_cast<char *>(binary.c_str()), const_cast<char *>(log.c_str()),
                    const_cast<char *>(config.c_str()), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const int rc = posix_spawn(&m_pid, binary.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      *why = "cannot start " + binary;
      m_pid = 0;
      return false;
    }
    btv::NetOptions quick;
    quick.connectTimeoutSeconds = 1;
    quick.timeoutSeconds = 2;
    const btv::PacsClient pacs(node(), quick);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < until) {
      if (pacs.echo())
        return true;
      int status = 0;
      if (::waitpid(m_pid, &status, WNOHANG) == m_pid) {
        m_pid = 0;
        *why = "Orthanc exited at start (its log is in " + m_dir.string() + ")";
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    *why = "Orthanc did not answer a C-ECHO within 30 s";
    return false;
  }
  /// Stops it (SIGTERM, then SIGKILL after 10 s); `kill` stops it at once, as a crash does.
  void stop(bool kill = false) {
    if (m_pid <= 0)
      return;
    ::kill(m_pid, kill ? SIGKILL : SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(m_pid, &status, WNOHANG) == m_pid) {
        m_pid = 0;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(m_pid, SIGKILL);
    ::waitpid(m_pid, &status, 0);
    m_pid = 0;
  }

  /// The node as we call it.
  [[nodiscard]] btv::DicomNode node() const {
    btv::DicomNode n;
    n.calledAeTitle = kAeTitle;
    n.host = "127.0.0.1";
    n.port = m_dicomPort;
    n.callingAeTitle = kOurAeTitle;
    return n;
  }
  [[nodiscard]] int dicomPort() const { return m_dicomPort; }
  /// The port Orthanc sends a C-MOVE to (our AE title's entry in its DicomModalities).
  [[nodiscard]] int movePort() const { return m_movePort; }

private:
  std::filesystem::path m_dir;
  int m_dicomPort = 0, m_httpPort = 0, m_movePort = 0;
  pid_t m_pid = 0;
};

} // namespace btv::test
