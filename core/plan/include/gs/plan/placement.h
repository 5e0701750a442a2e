#pragma once
// A state of the world as the planners see it, and the one way they step it:
// through the library's World, so that every rule (id order, blocking, eating,
// when an episode ends) is the env's by construction, never restated here.
#include <cstdint>
#include <vector>

#include "gs/base/geometry.h"
#include "gs/base/spec.h"
#include "gs/world/world.h"

namespace gs {

// Where everything stands at the start of an episode.
struct Placement {
  Cell guide;
  std::vector<Cell> scouts;
  std::vector<Cell> items;
};

// The placement the env draws for this world seed (World::reset).
Placement drawn_placement(const WorldSpec& spec, uint64_t world_seed);

// A state within an episode: the scouts' cells and which of the start's items are
// still in play (bit i: items[i]; Spread's goals are always all in play).
struct PlanState {
  std::vector<Cell> scouts;
  uint32_t alive = 0;
};

// The most items a plan state can track (one bit each).
constexpr int kMaxPlanItems = 31;

uint32_t all_alive(const Placement& start);

// Steps plan states of one placement through a World.
class Stepper {
 public:
  // Only the guide and the items of `start` are kept: the scouts come with each state.
  Stepper(const WorldSpec& spec, const Placement& start);

  // Writes the state one joint action (one action per scout) leads to into `to`,
  // and returns whether the episode ends with that step. Throws
  // std::invalid_argument (World::place) when `from` does not fit the spec.
  bool step(const PlanState& from, const std::vector<Action>& joint, PlanState& to);
  // The scout moves World blocked in the last step (walls or agents).
  int last_collisions() const { return last_collisions_; }

 private:
  World world_;
  Placement start_;
  std::vector<Cell> live_;  // scratch: the items in play, in their original order
  int last_collisions_ = 0;
};

// Every joint action of `scouts` scouts, 5^scouts of them, in counting order.
std::vector<std::vector<Action>> joint_actions(int scouts);

// Cell <-> index r * grid + c.
inline int cell_index(Cell c, int grid) { return c.row * grid + c.col; }
inline Cell cell_at(int index, int grid) {
  return Cell{static_cast<uint8_t>(index / grid), static_cast<uint8_t>(index % grid)};
}

}  // namespace gs
