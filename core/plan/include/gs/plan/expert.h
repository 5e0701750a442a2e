#pragma once
// The expert an imitation learner copies: for a state within an episode, the joint
// action (one action per scout) that starts an optimal plan. The label is a
// function of the state alone: the first joint action in counting order
// (joint_actions: scout 1's action most significant; up, left, right, down, stay)
// whose successor needs exactly one step fewer than the state itself.
//
// Each remaining length is found as cheaply as it can be proven: the relaxation's
// lower bound when a constructed plan meets it (both are then the optimum), else
// exact A* with the constructed plan's length as its cut-off.
#include <cstdint>
#include <vector>

#include "gs/plan/placement.h"

namespace gs {

struct ExpertStats {
  uint64_t labels = 0;          // joint actions returned
  uint64_t successors = 0;      // successor states examined
  uint64_t plans = 0;           // constructed plans built
  uint64_t searches = 0;        // exact A* searches run
};

class Expert {
 public:
  explicit Expert(const WorldSpec& spec) : spec_(spec) {}

  // `now`: the guide, the scouts and the items still in play (an episode not yet
  // over). Throws std::invalid_argument when `now` does not fit the spec.
  std::vector<Action> joint_action(const Placement& now);
  // The fewest steps that end the episode from `now`.
  int remaining_length(const Placement& now);

  const ExpertStats& stats() const { return stats_; }

 private:
  // Whether the episode can end from `state` within `steps` steps (0 < steps).
  bool ends_within(const Placement& state, int lower_bound, int steps);

  WorldSpec spec_;
  ExpertStats stats_;
};

}  // namespace gs
