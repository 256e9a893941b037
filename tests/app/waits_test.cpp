// No wait without an end (docs/reliability.md): a TraCI peer that accepts
// the connection and never answers ends the run within --traci-timeout,
// and SIGTERM ends it sooner, each with a summary; a peer that announces an
// absurd message length is refused before anything allocates it. The peer
// is a socket of this test on the loopback address.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

// Listens on a free loopback port, accepts, and says nothing until it is
// destroyed; or, given an answer, reads what the client sends first and
// writes that answer.
class SilentPeer {
 public:
  explicit SilentPeer(std::string answer = "") {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    const bool ok = ::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                    ::listen(listener_, 4) == 0 &&
                    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length) == 0;
    port_ = ok ? ntohs(address.sin_port) : 0;
    thread_ = std::thread([this, answer] {
      while (!stop_) {
        const int client = ::accept(listener_, nullptr, nullptr);
        if (client < 0) continue;
        clients_.push_back(client);
        if (answer.empty()) continue;
        char request[256];
        if (::recv(client, request, sizeof request, 0) > 0) ::send(client, answer.data(), answer.size(), MSG_NOSIGNAL);
      }
    });
  }
  ~SilentPeer() {
    stop_ = true;
    ::shutdown(listener_, SHUT_RDWR);
    ::close(listener_);
    thread_.join();
    for (int client : clients_) ::close(client);
  }
  int port() const { return port_; }

 private:
  int listener_{-1};
  int port_{0};
  std::atomic<bool> stop_{false};
  std::vector<int> clients_;
  std::thread thread_;
};

std::string RunArguments(int port, const std::filesystem::path& out, const std::string& timeout) {
  return "run " + (testing::SourceDir() / "scenarios/paper.yaml").string() + " --traci " + std::to_string(port) +
         " --traci-timeout " + timeout + " --quiet --no-render --out " + out.string();
}

TEST(Waits, ASilentTraciPeerEndsTheRunWithinTheTimeout) {
  SilentPeer peer;
  ASSERT_GT(peer.port(), 0);
  const auto out = testing::FreshDir("waits_silent");
  const auto start = std::chrono::steady_clock::now();
  const auto result = testing::RunCommand(kTandem + " " + RunArguments(peer.port(), out, "2"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("did not answer within 2 s"), std::string::npos) << result.output;
  EXPECT_LT(seconds, 30.0);
  const auto summary = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_FALSE(summary.at("completed").get<bool>());
}

TEST(Waits, SigtermEndsARunBlockedOnASilentPeer) {
  SilentPeer peer;
  ASSERT_GT(peer.port(), 0);
  const auto out = testing::FreshDir("waits_sigterm");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(
        "/bin/sh", "sh", "-c",
        ("exec " + kTandem + " " + RunArguments(peer.port(), out, "600") + " 2> " + (out.string() + ".log")).c_str(),
        static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto start = std::chrono::steady_clock::now();
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string log = testing::ReadFile(out.string() + ".log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << log;
  EXPECT_LT(seconds, 10.0) << log;
  EXPECT_NE(log.find("waited for the TraCI server"), std::string::npos) << log;
  EXPECT_FALSE(nlohmann::json::parse(testing::ReadFile(out / "summary.json")).at("completed").get<bool>());
}

// libtraci would allocate what the 4-byte length says (2 GB here) and wait
// for it; Tandem's relay refuses the length before libtraci sees it.
TEST(Waits, ATraciPeerAnnouncingAnAbsurdLengthIsRefusedAtOnce) {
  SilentPeer peer(std::string("\x7f\xff\xff\xff", 4) + std::string(64, 'x'));
  ASSERT_GT(peer.port(), 0);
  const auto out = testing::FreshDir("waits_absurd");
  const auto start = std::chrono::steady_clock::now();
  const auto result = testing::RunCommand(kTandem + " " + RunArguments(peer.port(), out, "600"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("sent a message of 2147483647 bytes"), std::string::npos) << result.output;
  EXPECT_LT(seconds, 30.0);
  rusage children{};
  ::getrusage(RUSAGE_CHILDREN, &children);
  EXPECT_LT(children.ru_maxrss, 1024L * 1024) << "peak resident memory of a child, kB";
  EXPECT_FALSE(nlohmann::json::parse(testing::ReadFile(out / "summary.json")).at("completed").get<bool>());
}

}  // namespace
}  // namespace tandem
