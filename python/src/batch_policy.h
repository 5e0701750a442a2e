#pragma once
// The shipped model acting for N worlds at once, exactly as gs-eval's scouts act:
// each (world, scout) has its own GreedyPolicy (the Eigen network and its loop
// escape), begun again whenever that world's episode changes; a scout that holds
// still (waiting for the team's lock) takes STAY without consulting its policy.
#include <cstdint>
#include <memory>
#include <vector>

#include "gs/agent/q_network.h"

namespace gs::binding {

class BatchPolicy {
 public:
  BatchPolicy(std::vector<std::shared_ptr<const QNetwork>> nets, const EscapeRule& escape, int envs);

  int envs() const { return envs_; }
  int scouts() const { return static_cast<int>(nets_.size()); }
  int fields() const { return nets_.front()->inputs(); }
  // observations: envs x scouts x fields; episodes: envs; held: envs x scouts;
  // actions (out): envs x scouts action indices.
  void act(const uint8_t* observations, const int64_t* episodes, const uint8_t* held, uint8_t* actions);

 private:
  std::vector<std::shared_ptr<const QNetwork>> nets_;
  int envs_;
  std::vector<GreedyPolicy> policies_;  // envs x scouts
  std::vector<int64_t> episode_;        // per world, the episode its policies are in (-1: none yet)
  Fields observation_;
};

}  // namespace gs::binding
