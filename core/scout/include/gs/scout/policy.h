#pragma once
// What a scout does with the observation it decoded (or recovered): a learned
// Q-network, or a baseline. Policies see only the fields that crossed the link.
#include <cstdint>

#include "gs/base/geometry.h"
#include "gs/base/rng.h"
#include "gs/base/spec.h"

namespace gs {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual void begin_episode(uint64_t /*episode*/) {}
  virtual Action act(const Fields& observation) = 0;
};

// Uniform random actions, reproducible per (seed, scout, episode).
class RandomPolicy final : public Policy {
 public:
  RandomPolicy(uint64_t seed, int scout_index) : seed_(hash_combine(seed, static_cast<uint64_t>(scout_index))) {}
  void begin_episode(uint64_t episode) override { rng_ = Rng(episode_seed(SeedStream::Policy, seed_, episode)); }
  Action act(const Fields&) override { return action_from_index(static_cast<int>(rng_.uniform(kActionCount))); }

 private:
  uint64_t seed_;
  Rng rng_{0};
};

}  // namespace gs
