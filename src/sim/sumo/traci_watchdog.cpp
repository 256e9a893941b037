#include "sim/sumo/traci_watchdog.h"

#include <utility>

#include "sim/process/interrupt.h"

namespace tandem::sim {
namespace {

constexpr auto kPoll = std::chrono::milliseconds(100);
constexpr auto kInterruptGrace = std::chrono::milliseconds(500);

}  // namespace

TraciWatchdog::TraciWatchdog(std::function<void()> cut, double reply_timeout_s)
    : cut_(std::move(cut)), reply_timeout_s_(reply_timeout_s), thread_([this] { Watch(); }) {}

TraciWatchdog::~TraciWatchdog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void TraciWatchdog::Arm() {
  const std::lock_guard<std::mutex> lock(mutex_);
  armed_since_ = std::chrono::steady_clock::now();
}

void TraciWatchdog::Disarm() {
  const std::lock_guard<std::mutex> lock(mutex_);
  armed_since_.reset();
}

std::optional<int> TraciWatchdog::interrupt() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return interrupt_;
}

void TraciWatchdog::Watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, kPoll);
    if (stop_ || !armed_since_ || fired_) continue;
    const auto waited = std::chrono::steady_clock::now() - *armed_since_;
    // A pending interrupt is left where the loop finds it (PendingInterrupt
    // keeps what it takes); the watchdog only ends the wait that hides it.
    const std::optional<int> signal = waited > kInterruptGrace ? PendingInterrupt() : std::nullopt;
    const bool timed_out = waited > std::chrono::duration<double>(reply_timeout_s_);
    if (!signal && !timed_out) continue;
    interrupt_ = signal;
    fired_ = true;
    cut_();
  }
}

}  // namespace tandem::sim
