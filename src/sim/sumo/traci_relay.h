#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace tandem::sim {

// The largest TraCI message Tandem accepts from a server. A step's replies
// for a thousand vehicles are a few hundred kB; libtraci would allocate
// whatever a peer's 4-byte length says (up to 2 GB) before reading it.
constexpr std::uint32_t kMaxTraciMessageBytes = 64u << 20;

// No wait without an end (docs/reliability.md): Tandem's own connection to
// a TraCI server, which libtraci reaches through a relay on the loopback
// address.
// - Connecting is bounded: a server that refuses is tried again until
//   `connect_timeout_s` (a server still starting up), a host that does not
//   answer is given up at the same time, and every failure is one
//   SumoUnavailable line; SIGINT and SIGTERM end the wait.
// - Every message from the server is checked before libtraci sees it: a
//   length below 4 or above kMaxTraciMessageBytes cuts the connection, and
//   `refused_length()` says which length, so that libtraci's receive fails
//   at once and the session can say why.
class TraciRelay {
 public:
  TraciRelay(const std::string& host, int port, double connect_timeout_s);
  ~TraciRelay();
  TraciRelay(const TraciRelay&) = delete;
  TraciRelay& operator=(const TraciRelay&) = delete;

  // Where libtraci connects (127.0.0.1).
  int local_port() const { return local_port_; }
  // Ends the connection on both sides; libtraci's call under way fails.
  void Cut() const;
  // The length of the message the relay refused, if it refused one.
  std::optional<std::uint32_t> refused_length() const;

 private:
  void Relay();
  bool Forward(int from, int to, bool from_server);

  int upstream_{-1};             // to the server
  int listener_{-1};             // for libtraci's one connection
  std::atomic<int> client_{-1};  // libtraci's end, once accepted
  int wake_[2]{-1, -1};
  int local_port_{0};
  // The server's stream: the bytes of a length header read so far, and what
  // is left of the message it announced.
  std::uint8_t header_[4]{};
  int header_bytes_{0};
  std::uint64_t body_left_{0};
  mutable std::mutex mutex_;
  std::optional<std::uint32_t> refused_length_;
  std::thread thread_;
};

}  // namespace tandem::sim
