#include "gs/plan/placement.h"

#include <stdexcept>
#include <string>

#include "gs/base/rng.h"

namespace gs {

Placement drawn_placement(const WorldSpec& spec, uint64_t world_seed) {
  World world(spec);
  world.reset(world_seed);
  return Placement{world.guide(), world.scouts(), world.items()};
}

uint32_t all_alive(const Placement& start) {
  return start.items.size() >= 32 ? ~0u : (1u << start.items.size()) - 1u;
}

Stepper::Stepper(const WorldSpec& spec, const Placement& start) : world_(spec), start_(start) {
  if (static_cast<int>(start.items.size()) > kMaxPlanItems)
    throw std::invalid_argument("plan: at most " + std::to_string(kMaxPlanItems) + " items");
}

bool Stepper::step(const PlanState& from, const std::vector<Action>& joint, PlanState& to) {
  live_.clear();
  for (size_t i = 0; i < start_.items.size(); ++i)
    if (from.alive >> i & 1u) live_.push_back(start_.items[i]);
  world_.place(start_.guide, from.scouts, live_);
  const StepOutcome outcome = world_.step(joint);
  last_collisions_ = outcome.collisions;
  to.scouts = world_.scouts();
  // World keeps the items it was given in order and drops the eaten ones: map back.
  const std::vector<Cell> left = world_.items();
  to.alive = 0;
  size_t next = 0;
  for (size_t i = 0; i < start_.items.size() && next < left.size(); ++i)
    if ((from.alive >> i & 1u) && start_.items[i] == left[next]) {
      to.alive |= 1u << i;
      ++next;
    }
  return outcome.done;
}

std::vector<std::vector<Action>> joint_actions(int scouts) {
  std::vector<std::vector<Action>> all{{}};
  for (int s = 0; s < scouts; ++s) {
    std::vector<std::vector<Action>> longer;
    longer.reserve(all.size() * kActionCount);
    for (const auto& prefix : all)
      for (int a = 0; a < kActionCount; ++a) {
        longer.push_back(prefix);
        longer.back().push_back(action_from_index(a));
      }
    all = std::move(longer);
  }
  return all;
}

}  // namespace gs
