#pragma once
// The expert an imitation learner copies: for a state within an episode, the joint
// action (one action per scout) that starts an optimal plan. The label is a
// function of the state alone, and one a network can learn: of the joint actions
// whose successor needs exactly one step fewer than the state itself, the one that
// ends the episode, else the one whose successor leaves the scouts the least
// relaxed route in all (each scout's share of the relaxation's assignment: every
// scout gets on with its own part, not only the one that sets the length), then
// the fewest scouts not staying (an idle scout stays, and a blocked move is not
// asked for), then the first in counting order (joint_actions: scout 1's action
// most significant; up, left, right, down, stay).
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
  // Every joint action that starts an optimal plan, in the tie-break's order (the
  // first is joint_action's): the targets of a set-valued imitation loss, where a
  // network need not learn the tie-break. Dearer: each successor is judged.
  std::vector<std::vector<Action>> optimal_joint_actions(const Placement& now);
  // The cheaper label for big teams (train.imitation.expert: plan): the first joint
  // action of constructed_plan(spec, now), one plan per state instead of 5^M
  // successors judged. Optimal wherever that plan meets the relaxation's bound; where
  // no priority order yields a plan, joint_action's label (the exact one) instead.
  std::vector<Action> planned_action(const Placement& now);
  // The fewest steps that end the episode from `now`.
  int remaining_length(const Placement& now);

  const ExpertStats& stats() const { return stats_; }

 private:
  // Whether the episode can end from `state` within `steps` steps (0 < steps).
  bool ends_within(const Placement& state, int lower_bound, int steps);
  // The optimal joint actions in tie-break order: the first alone, or all.
  std::vector<const std::vector<Action>*> optimal_in_order(const Placement& now, bool all);
  const std::vector<std::vector<Action>>& joints_of(int scouts);

  WorldSpec spec_;
  ExpertStats stats_;
  std::vector<std::vector<Action>> joints_;  // joint_actions(spec_.scouts), made once
};

}  // namespace gs
