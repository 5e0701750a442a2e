#pragma once
// The Guide-and-Scout grid world (§5): its rules (gs/world/rules.h) and the draw of
// a new episode's state from a seed. Only the env server, the guide's side of an
// in-process run, the planner and the trainer hold a World; scouts never link this
// library (a belief scout's model is a WorldRules, which has no reset).
#include <cstdint>

#include "gs/world/rules.h"

namespace gs {

class World : public WorldRules {
 public:
  // Throws std::invalid_argument naming the key when the spec is invalid.
  explicit World(const WorldSpec& spec) : WorldRules(spec) {}

  // A new episode: items first, then the guide, then the scouts, each on a
  // uniformly random free cell.
  void reset(uint64_t seed);
};

}  // namespace gs
