#pragma once
// Runs one job per scout in parallel and waits for all of them: the learners
// optimise concurrently, one thread each, in lockstep with the world. Workers
// spin briefly before sleeping, because a step's jobs come every ~100 µs.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gs {

class StepPool {
 public:
  // The calling thread is one of the threads; on_start runs first on each of the
  // others (e.g. to pin a library's per-thread settings).
  StepPool(int threads, const std::function<void()>& on_start);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs job(i) for every i in [0, n); thread k takes the i with i % threads == k.
  void run(int n, const std::function<void(int)>& job);

 private:
  void work(int thread);
  void share(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
};

}  // namespace gs
