#include "gs/plan/expert.h"

#include <algorithm>
#include <stdexcept>

#include "gs/plan/optimal.h"
#include "gs/plan/prioritised.h"
#include "gs/plan/relaxation.h"

namespace gs {

namespace {

// The placement of a plan state: the items of `start` still alive in it.
Placement placement_of(const Placement& start, const PlanState& state) {
  Placement p{start.guide, state.scouts, {}};
  for (size_t i = 0; i < start.items.size(); ++i)
    if (state.alive >> i & 1u) p.items.push_back(start.items[i]);
  return p;
}

bool same_state(const PlanState& a, const PlanState& b) { return a.alive == b.alive && a.scouts == b.scouts; }

}  // namespace

bool Expert::ends_within(const Placement& state, int lower_bound, int steps) {
  if (lower_bound > steps) return false;
  ++stats_.plans;
  const auto plan = constructed_plan(spec_, state);
  const int known = plan ? static_cast<int>(plan->steps.size()) : 0;
  if (plan && known <= steps) return true;
  ++stats_.searches;
  // Cut off at steps + 1: the search then only looks for plans of at most `steps`.
  const int cutoff = plan ? std::min(known, steps + 1) : steps + 1;
  return optimal_length(spec_, state, cutoff) <= steps;
}

int Expert::remaining_length(const Placement& now) {
  const int lower = Relaxation(spec_, now).bound(now.scouts, all_alive(now));
  ++stats_.plans;
  const auto plan = constructed_plan(spec_, now);
  const int known = plan ? static_cast<int>(plan->steps.size()) : 0;
  if (known == lower) return lower;
  ++stats_.searches;
  return optimal_length(spec_, now, known);
}

std::vector<Action> Expert::joint_action(const Placement& now) {
  const int remaining = remaining_length(now);
  const Relaxation relaxation(spec_, now);
  Stepper stepper(spec_, now);
  const PlanState here{now.scouts, all_alive(now)};
  // Successors already judged: blocked moves make many joint actions lead to one state.
  std::vector<std::pair<PlanState, bool>> judged;
  PlanState next;
  for (const auto& joint : joint_actions(spec_.scouts)) {
    ++stats_.successors;
    const bool done = stepper.step(here, joint, next);
    bool optimal = false;
    if (done) {
      optimal = remaining == 1;
    } else if (remaining > 1) {
      const auto seen = std::find_if(judged.begin(), judged.end(), [&](const auto& j) { return same_state(j.first, next); });
      if (seen != judged.end()) {
        optimal = seen->second;
      } else {
        optimal = ends_within(placement_of(now, next), relaxation.bound(next.scouts, next.alive), remaining - 1);
        judged.emplace_back(next, optimal);
      }
    }
    if (optimal) {
      ++stats_.labels;
      return joint;
    }
  }
  // Unreachable: an optimal plan's first step is one of the joint actions.
  throw std::logic_error("expert: no joint action starts an optimal plan");
}

}  // namespace gs
