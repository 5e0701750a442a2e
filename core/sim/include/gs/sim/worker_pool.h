#pragma once
// A fixed set of threads that run one job over a range [0, n) together, the
// caller's thread included, each taking the next chunk of the range as it finishes
// one (on a shared machine one core is often slower than the other: fixed halves
// would leave the fast one waiting); run() returns when every chunk is done.
// Threads wait on a condition variable between jobs, so a pool costs nothing while
// idle and a step of a thousand worlds pays one wake-up per thread.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gs {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);  // threads >= 1; threads - 1 are started
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // job(begin, end) over chunks of [0, n); rethrows the first exception a chunk threw.
  void run(int n, const std::function<void(int, int)>& job);

 private:
  void work();
  void run_chunks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int n_ = 0;
  int chunk_ = 1;
  std::atomic<int> next_{0};
  uint64_t generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
  std::exception_ptr failure_;
};

}  // namespace gs
