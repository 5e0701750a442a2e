#include "gs/learn/step_pool.h"

namespace gs {

StepPool::StepPool(int threads, const std::function<void()>& on_start) {
  for (int k = 1; k < threads; ++k)
    workers_.emplace_back([this, k, on_start] {
      on_start();
      work(k);
    });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void StepPool::share(int thread) {
  for (int i = thread; i < n_; i += threads()) (*job_)(i);
}

void StepPool::run(int n, const std::function<void(int)>& job) {
  if (workers_.empty()) {
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  job_ = &job;
  n_ = n;
  pending_.store(static_cast<int>(workers_.size()));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  share(0);
  while (pending_.load(std::memory_order_acquire) != 0) std::this_thread::yield();
}

void StepPool::work(int thread) {
  uint64_t seen = 0;
  for (;;) {
    for (int spin = 0; generation_.load(std::memory_order_acquire) == seen && spin < 20000; ++spin) {
    }
    if (generation_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return generation_.load() != seen; });
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_) return;
    share(thread);
    pending_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace gs
