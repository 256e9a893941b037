#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tandem::sim {

// A fixed set of worker threads for one parallel loop at a time: the
// vehicles of a step decide at once (tandem run --threads). The caller
// works too, so `threads` counts it. Results go wherever `body` puts them;
// the pool adds no order of its own, so outputs stay deterministic when
// each index writes only its own slot.
class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs body(0) .. body(n - 1), each once, and returns when all are done;
  // the first exception a body throws is rethrown here.
  void ParallelFor(std::size_t n, const std::function<void(std::size_t)>& body);

 private:
  void Work();
  void RunShare();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* body_{nullptr};
  std::size_t size_{0};
  std::size_t next_{0};
  std::size_t finished_{0};
  std::size_t generation_{0};
  int busy_{0};
  bool stopping_{false};
  std::exception_ptr error_;
};

// The number of threads `--threads 0` means: the machine's cores.
int DefaultThreads();

}  // namespace tandem::sim
