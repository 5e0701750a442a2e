#pragma once
// The Guide-and-Scout grid world's rules (§5): one guide that sees but cannot move,
// M scouts that move but see nothing, T items (treats to eat, or goals to hold).
// A WorldRules is a state and what the rules do with it: place() a state, step()
// it, observe() it, render() it. It cannot draw a state from a seed: that is
// World's (gs/world/world.h, library gs_world), which only the env server, the
// guide's side of an in-process run, the planner and the trainer link. A belief
// scout runs WorldRules as its model of the world (library gs_rules), so nothing a
// scout links could rebuild the true world from the run's seed.
#include <cstdint>
#include <string>
#include <vector>

#include "gs/base/geometry.h"
#include "gs/base/spec.h"

namespace gs {

struct StepOutcome {
  int reward = 0;
  bool done = false;
  int collisions = 0;  // scout moves blocked this step (walls or agents)
  int eaten = 0;       // FindingTreat: treats eaten this step
};

class WorldRules {
 public:
  // Throws std::invalid_argument naming the key when the spec is invalid.
  explicit WorldRules(const WorldSpec& spec);

  // A hand-built state (tests, replays, a scout's hypotheses, World::reset's draw).
  // FindingTreat may be given fewer items than the spec's: the rest are eaten.
  // Throws if cells clash or leave the grid.
  void place(Cell guide, const std::vector<Cell>& scouts, const std::vector<Cell>& items);

  // Scouts move one after another in id order; scout i+1 may enter the cell
  // scout i just left. A move off the grid or onto an agent is blocked.
  StepOutcome step(const std::vector<Action>& scout_actions);

  // The guide's encoding (13): guide, scouts, then the items still in play
  // (eaten treats' slots dropped, the tail zero-filled). Reuses out's storage.
  void observe(Fields& out) const;

  const WorldSpec& spec() const { return spec_; }
  Cell guide() const { return guide_; }
  const std::vector<Cell>& scouts() const { return scouts_; }
  // Items still in play, in their original order.
  std::vector<Cell> items() const;
  int items_in_play() const { return remaining_; }
  int steps() const { return steps_; }
  // Every joint action this episode stepped with, folded in order: two runs that
  // played the same moves have the same digest (whatever their lengths and returns
  // say), which is how a run over DDS is compared with one in process.
  uint64_t play_digest() const { return play_digest_; }
  bool done() const { return done_; }

  // ASCII picture of the grid, in the seed's style.
  std::string render() const;

 private:
  // A scan of the agents, not a per-cell index: a state is copied per hypothesis in
  // a belief scout's beam, and a K x K index would make each copy cost the grid.
  bool agent_at(Cell c) const;
  int item_at(Cell c) const;
  void begin_episode();
  int finding_treat_reward(int eaten) const;
  int spread_reward(int collisions, bool done) const;
  bool all_goals_held() const;

  WorldSpec spec_;
  Cell guide_;
  std::vector<Cell> scouts_;
  std::vector<Cell> items_;       // every item, eaten or not
  std::vector<uint8_t> alive_;    // FindingTreat: 1 while the treat is uneaten
  int remaining_ = 0;
  int steps_ = 0;
  uint64_t play_digest_ = 0;
  bool done_ = false;
};

// A play digest as results files write it: 16 hex digits (JSON numbers lose 64-bit integers).
std::string digest_hex(uint64_t digest);

}  // namespace gs
