#include "gs/sim/worker_pool.h"

#include <algorithm>
#include <stdexcept>

namespace gs {

WorkerPool::WorkerPool(int threads) {
  if (threads < 1) throw std::invalid_argument("threads: " + std::to_string(threads) + " (must be at least 1)");
  for (int s = 1; s < threads; ++s) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::run_chunks() {
  for (int begin; (begin = next_.fetch_add(chunk_)) < n_;) {
    try {
      (*job_)(begin, std::min(n_, begin + chunk_));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
  }
}

void WorkerPool::work() {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    run_chunks();
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

void WorkerPool::run(int n, const std::function<void(int, int)>& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    n_ = n;
    chunk_ = std::max(1, n / (8 * threads()));  // small enough to balance, big enough to keep each world's data hot
    next_.store(0);
    failure_ = nullptr;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  run_chunks();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  job_ = nullptr;
  if (failure_) std::rethrow_exception(failure_);
}

}  // namespace gs
