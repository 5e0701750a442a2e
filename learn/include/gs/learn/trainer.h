#pragma once
// Training as the report does it (§6.2.1): every scout an independent DQN
// learner, all acting in one world over the noise-free link, ε decaying per
// episode. Deterministic by seed, whatever the thread count.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/train_spec.h"
#include "gs/base/spec.h"
#include "gs/learn/dqn.h"

namespace gs {

struct TrainProgress {
  long episode = 0;           // episodes finished
  double mean_steps = 0;      // over the last 1,000 episodes
  double epsilon = 0;
  double steps_per_second = 0;
  long env_steps = 0;
};

class Trainer {
 public:
  Trainer(const WorldSpec& world, const TrainSpec& spec, uint64_t seed);
  ~Trainer();

  // Trains until spec.episodes are done or `stop` is set (checked between
  // episodes). Calls progress about every `progress_seconds`.
  void run(const std::atomic<bool>& stop, const std::function<void(const TrainProgress&)>& progress,
           double progress_seconds = 2.0);

  long episodes_done() const;
  const std::vector<int>& episode_steps() const;  // per finished episode
  std::vector<QNetwork> networks() const;          // one per scout, as deployed

  // A checkpoint is one safetensors file; loading it continues bit-for-bit.
  void save_checkpoint(const std::string& path) const;
  void load_checkpoint(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
