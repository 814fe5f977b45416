// A small fixed-size thread pool for independent fitness evaluations.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace wmrnav {

/// parallelFor() hands indices 0..n-1 to the calling thread plus size()-1 workers. Indices are
/// taken dynamically (evaluations can differ a lot in cost); results must therefore be written to
/// per-index slots, never accumulated in completion order.
class ThreadPool {
 public:
  /// @param threads total threads including the caller; 0 = std::thread::hardware_concurrency().
  explicit ThreadPool(unsigned threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  /// Runs body(i) for every i in [0, n) and returns when all are done. If a call throws, the
  /// remaining indices are skipped and the first exception is rethrown here. Not re-entrant.
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& body);

 private:
  void workerLoop();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t epoch_ = 0;
  unsigned busy_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

}  // namespace wmrnav
