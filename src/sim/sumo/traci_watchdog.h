#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace tandem::sim {

// No wait without an end (docs/reliability.md): libtraci blocks in a receive
// for as long as its server is silent, with SIGINT and SIGTERM held. While a
// TraCI call is under way this watchdog cuts the connection (`cut`, the
// relay's: traci_relay.h), so that the call fails at once, when the call has
// waited longer than the reply timeout, or when SIGINT or SIGTERM has been
// pending for half a second. The session then says why.
class TraciWatchdog {
 public:
  TraciWatchdog(std::function<void()> cut, double reply_timeout_s);
  ~TraciWatchdog();
  TraciWatchdog(const TraciWatchdog&) = delete;
  TraciWatchdog& operator=(const TraciWatchdog&) = delete;

  void Arm();     // a call begins
  void Disarm();  // it returned
  bool fired() const { return fired_; }
  // The interrupt that made it cut the connection; nothing after a timeout.
  std::optional<int> interrupt() const;
  double reply_timeout_s() const { return reply_timeout_s_; }

 private:
  void Watch();

  std::function<void()> cut_;
  double reply_timeout_s_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::chrono::steady_clock::time_point> armed_since_;
  bool stop_{false};
  std::atomic<bool> fired_{false};
  std::optional<int> interrupt_;
  std::thread thread_;
};

}  // namespace tandem::sim
