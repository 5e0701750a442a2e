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

// The relaxed routes of every scout from `state`, summed (items as indices of start).
int total_route(const Relaxation& relaxation, const Placement& start, const PlanState& state) {
  const auto heading = relaxation.assignment(state.scouts, state.alive);
  int total = 0;
  for (size_t s = 0; s < heading.size(); ++s) {
    Cell at = state.scouts[s];
    for (int item : heading[s]) {
      total += relaxation.distance(item, at);
      at = start.items[static_cast<size_t>(item)];
    }
  }
  return total;
}

// One joint action's successor and its place in the tie-break.
struct Candidate {
  int order[4];  // not done; total route; scouts not staying; counting order
  const std::vector<Action>* joint;
  PlanState next;
  bool done;
  bool operator<(const Candidate& other) const { return std::lexicographical_compare(order, order + 4, other.order, other.order + 4); }
};

}  // namespace

bool Expert::ends_within(const Placement& state, int lower_bound, int steps) {
  if (lower_bound > steps) return false;
  ++stats_.plans;
  const auto plan = constructed_plan(spec_, state, static_cast<size_t>(steps));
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

std::vector<Action> Expert::planned_action(const Placement& now) {
  ++stats_.plans;
  const auto plan = constructed_plan(spec_, now);
  if (!plan) return joint_action(now);
  ++stats_.labels;
  return plan->steps.front();
}

std::vector<const std::vector<Action>*> Expert::optimal_in_order(const Placement& now, bool all) {
  const int remaining = remaining_length(now);
  const Relaxation relaxation(spec_, now);
  Stepper stepper(spec_, now);
  const PlanState here{now.scouts, all_alive(now)};
  const auto& joints = joints_of(spec_.scouts);
  std::vector<Candidate> candidates(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    Candidate& c = candidates[j];
    c.joint = &joints[j];
    c.done = stepper.step(here, joints[j], c.next);
    const auto moving = std::count_if(joints[j].begin(), joints[j].end(), [](Action a) { return a != Action::Stay; });
    c.order[0] = c.done ? 0 : 1;
    c.order[1] = c.done ? 0 : total_route(relaxation, now, c.next);
    c.order[2] = static_cast<int>(moving);
    c.order[3] = static_cast<int>(j);
  }
  std::sort(candidates.begin(), candidates.end());
  // Successors already judged: blocked moves make many joint actions lead to one state.
  std::vector<std::pair<PlanState, bool>> judged;
  std::vector<const std::vector<Action>*> optimal;
  for (const Candidate& c : candidates) {
    ++stats_.successors;
    bool starts_optimal = false;
    if (c.done) {
      starts_optimal = remaining == 1;
    } else if (remaining > 1) {
      const auto seen = std::find_if(judged.begin(), judged.end(), [&](const auto& j) { return same_state(j.first, c.next); });
      if (seen != judged.end()) {
        starts_optimal = seen->second;
      } else {
        starts_optimal = ends_within(placement_of(now, c.next), relaxation.bound(c.next.scouts, c.next.alive), remaining - 1);
        judged.emplace_back(c.next, starts_optimal);
      }
    }
    if (!starts_optimal) continue;
    optimal.push_back(c.joint);
    if (!all) break;
  }
  // Never empty: an optimal plan's first step is one of the joint actions.
  if (optimal.empty()) throw std::logic_error("expert: no joint action starts an optimal plan");
  ++stats_.labels;
  return optimal;
}

std::vector<Action> Expert::joint_action(const Placement& now) { return *optimal_in_order(now, false).front(); }

std::vector<std::vector<Action>> Expert::optimal_joint_actions(const Placement& now) {
  std::vector<std::vector<Action>> out;
  for (const auto* joint : optimal_in_order(now, true)) out.push_back(*joint);
  return out;
}

const std::vector<std::vector<Action>>& Expert::joints_of(int scouts) {
  if (joints_.empty()) joints_ = joint_actions(scouts);
  return joints_;
}

}  // namespace gs
