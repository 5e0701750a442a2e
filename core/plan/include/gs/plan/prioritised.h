#pragma once
// A proven upper bound: a collision-free joint plan, built by prioritised planning
// along the relaxation's assignment, then run through World. Scouts are planned one
// at a time in space and time around those planned before them (the guide is a
// wall; the not-yet-planned scouts are walls at their start cells, or, tried too,
// must get out of the way in time); the id-order rules are
// part of the search: a scout may enter a cell a lower-id scout leaves in the same
// step, never one a higher-id scout leaves. Several priority orders are tried and
// the shortest plan kept. Whatever the planner's reasoning, the length returned is
// the one World gives: the plan is real.
#include <optional>
#include <vector>

#include "gs/plan/placement.h"

namespace gs {

struct ConstructedPlan {
  std::vector<std::vector<Action>> steps;  // one joint action per step; the episode ends with the last
  int collisions = 0;                      // scout moves World blocked while running it (the planner expects 0)
};

// Nothing when no priority order yields a plan that ends the episode. The shortest
// over every order, or, given `good_enough`, the first of at most that many steps
// (a caller that only asks whether a plan that short exists stops there).
std::optional<ConstructedPlan> constructed_plan(const WorldSpec& spec, const Placement& start, size_t good_enough = 0);

}  // namespace gs
