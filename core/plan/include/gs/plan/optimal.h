#pragma once
// The exact optimum: the fewest steps any joint policy with full information needs
// to end an episode, one placement at a time (A*) or over every placement of a
// small world at once (retrograde search).
#include <cstdint>
#include <functional>
#include <map>

#include "gs/plan/placement.h"

namespace gs {

// How many placements have each episode length.
struct LengthCounts {
  std::map<int, uint64_t> count;

  void add(int length, uint64_t times = 1) { count[length] += times; }
  uint64_t total() const;
  double mean() const;
  // Half-width of the 95% confidence interval of the mean, for sampled placements.
  double ci95() const;
};

// A* over joint moves (5^M per step) from `start`, with the relaxation as its
// consistent heuristic and `known_length` (the length of a real plan, 0 if none)
// as a cut-off. Throws std::invalid_argument when a state does not fit a 64-bit key,
// std::runtime_error when no joint plan ends the episode.
int optimal_length(const WorldSpec& spec, const Placement& start, int known_length = 0);

// Every start placement of the world (all item sets, guide cells and scout cells,
// each equally likely, as World::reset draws them) with its exact optimum. It
// solves each item set and guide cell once for every scout placement, by layers
// back from the episode's end, and each of them once per symmetry class of the
// square (the rules do not change under rotations and reflections).
// progress(done, total) counts those (item set, guide) configurations.
LengthCounts enumerate_optimal_lengths(const WorldSpec& spec,
                                       const std::function<void(uint64_t done, uint64_t total)>& progress = {});

// The World steps enumerate_optimal_lengths would take (before symmetry).
double enumeration_work(const WorldSpec& spec);

}  // namespace gs
