#include "sim/sumo/traci_relay.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "core/errors.h"
#include "core/number_format.h"
#include "sim/process/interrupt.h"

namespace tandem::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kSlice = std::chrono::milliseconds(100);  // how often a wait looks for SIGINT and SIGTERM
constexpr auto kRefusedPause = std::chrono::milliseconds(50);

int RemainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::clamp<long long>(left.count(), 0, kSlice.count()));
}

void ThrowIfInterrupted(const std::string& what) {
  if (const std::optional<int> signal = PendingInterrupt()) {
    throw Interrupted(*signal, "interrupted by " + SignalName(*signal) + " while " + what);
  }
}

// One non-blocking connect to `address`, waited for in slices until
// `deadline`: the socket, or -1 with errno set (ETIMEDOUT at the deadline).
int ConnectBefore(const addrinfo& address, Clock::time_point deadline, const std::string& what) {
  const int fd = ::socket(address.ai_family, address.ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, address.ai_protocol);
  if (fd < 0) return -1;
  int error = ::connect(fd, address.ai_addr, address.ai_addrlen) == 0 ? 0 : errno;
  while (error == EINPROGRESS) {
    ThrowIfInterrupted(what);
    pollfd ready{fd, POLLOUT, 0};
    if (::poll(&ready, 1, RemainingMs(deadline)) > 0) {
      socklen_t length = sizeof error;
      if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) != 0) error = errno;
    } else if (Clock::now() >= deadline) {
      error = ETIMEDOUT;
    }
  }
  if (error != 0) {
    ::close(fd);
    errno = error;
    return -1;
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

// Tries every address of host:port until one accepts; a refusal (a server
// still starting up) is tried again until the deadline.
int ConnectToServer(const std::string& host, int port, double timeout_s) {
  const std::string where = host + ":" + std::to_string(port);
  const std::string what = "connecting with TraCI to " + where;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int status = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); status != 0) {
    throw SumoUnavailable("cannot find the TraCI host '" + host + "' (" + ::gai_strerror(status) + ")");
  }
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  int last_error = 0;
  while (true) {
    for (const addrinfo* address = found; address; address = address->ai_next) {
      const int fd = ConnectBefore(*address, deadline, what);
      if (fd >= 0) {
        ::freeaddrinfo(found);
        return fd;
      }
      last_error = errno;
    }
    if (Clock::now() >= deadline || last_error != ECONNREFUSED) break;
    ThrowIfInterrupted(what);
    std::this_thread::sleep_for(kRefusedPause);
  }
  ::freeaddrinfo(found);
  if (last_error == ECONNREFUSED) {
    throw SumoUnavailable("no SUMO server at " + where + " (nothing listens there; start sumo or sumo-gui with " +
                          "the options of `tandem sumo-args` first)");
  }
  if (last_error == ETIMEDOUT) {
    throw SumoUnavailable("the TraCI host " + where + " did not answer within " + FormatDouble(timeout_s) +
                          " s (--traci-connect-timeout sets the wait)");
  }
  throw SumoUnavailable("cannot reach the TraCI server at " + where + " (" + std::strerror(last_error) + ")");
}

// A listening socket on 127.0.0.1 at a port the kernel picks.
int ListenOnLoopback(int& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(fd, 1) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    const std::string cause = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw RuntimeFailure("cannot open a loopback socket for the TraCI relay (" + cause + ")");
  }
  port = ntohs(address.sin_port);
  return fd;
}

bool SendAll(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t sent = ::send(fd, data, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

}  // namespace

TraciRelay::TraciRelay(const std::string& host, int port, double connect_timeout_s) {
  upstream_ = ConnectToServer(host, port, connect_timeout_s);
  try {
    listener_ = ListenOnLoopback(local_port_);
    if (::pipe2(wake_, O_CLOEXEC) != 0) throw RuntimeFailure("cannot open a pipe for the TraCI relay");
  } catch (...) {
    ::close(upstream_);
    if (listener_ >= 0) ::close(listener_);
    throw;
  }
  thread_ = std::thread([this] { Relay(); });
}

TraciRelay::~TraciRelay() {
  Cut();
  thread_.join();
  for (int fd : {upstream_, listener_, client_.load(), wake_[0], wake_[1]}) {
    if (fd >= 0) ::close(fd);
  }
}

void TraciRelay::Cut() const {
  ::shutdown(upstream_, SHUT_RDWR);
  if (const int client = client_.load(); client >= 0) ::shutdown(client, SHUT_RDWR);
  const char byte = 0;
  [[maybe_unused]] const ssize_t written = ::write(wake_[1], &byte, 1);
}

std::optional<std::uint32_t> TraciRelay::refused_length() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return refused_length_;
}

void TraciRelay::Relay() {
  pollfd waiting[2] = {{listener_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
  while (::poll(waiting, 2, -1) < 0 && errno == EINTR) {}
  if (waiting[1].revents != 0 || (waiting[0].revents & POLLIN) == 0) return;
  client_ = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
  if (client_ < 0) return;
  while (true) {
    pollfd ready[3] = {{client_, POLLIN, 0}, {upstream_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    if (::poll(ready, 3, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (ready[2].revents != 0) break;
    if (ready[0].revents != 0 && !Forward(client_, upstream_, false)) break;
    if (ready[1].revents != 0 && !Forward(upstream_, client_, true)) break;
  }
  // Either side gone, or a message refused: the other side learns at once.
  ::shutdown(upstream_, SHUT_RDWR);
  ::shutdown(client_, SHUT_RDWR);
}

bool TraciRelay::Forward(int from, int to, bool from_server) {
  std::uint8_t buffer[1 << 16];
  const ssize_t got = ::recv(from, buffer, sizeof buffer, 0);
  if (got < 0 && errno == EINTR) return true;
  if (got <= 0) return false;
  if (from_server) {
    // TraCI frames every message with its length, 4 bytes big-endian, the
    // header included.
    for (ssize_t at = 0; at < got;) {
      if (body_left_ > 0) {
        const auto take = std::min<std::uint64_t>(body_left_, static_cast<std::uint64_t>(got - at));
        body_left_ -= take;
        at += static_cast<ssize_t>(take);
        continue;
      }
      header_[header_bytes_++] = buffer[at++];
      if (header_bytes_ < 4) continue;
      header_bytes_ = 0;
      const std::uint32_t length = (std::uint32_t{header_[0]} << 24) | (std::uint32_t{header_[1]} << 16) |
                                   (std::uint32_t{header_[2]} << 8) | std::uint32_t{header_[3]};
      if (length < 4 || length > kMaxTraciMessageBytes) {
        const std::lock_guard<std::mutex> lock(mutex_);
        refused_length_ = length;
        return false;
      }
      body_left_ = length - 4;
    }
  }
  return SendAll(to, buffer, static_cast<std::size_t>(got));
}

}  // namespace tandem::sim
