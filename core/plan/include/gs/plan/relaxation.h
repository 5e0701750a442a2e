#pragma once
// The relaxed problem: scouts that never block one another (only the grid's edge
// and the guide stand in their way). Its optimum is a proven lower bound on the
// real one, and a consistent A* heuristic (one step changes it by at most one):
//   FindingTreat: the min over assignments of treats to scouts and visiting
//                 orders of the longest route;
//   Spread:       the min over matchings of goals to distinct scouts of the
//                 longest distance (a bottleneck matching).
// Distances are shortest paths on the grid around the guide.
#include <cstdint>
#include <vector>

#include "gs/plan/placement.h"

namespace gs {

class Relaxation {
 public:
  // Throws std::invalid_argument when the relaxation is out of reach (FindingTreat
  // with more than kMaxRelaxedTreats treats, Spread with more than kMaxRelaxedScouts
  // scouts) or the episode can never end (Spread with more goals than scouts).
  Relaxation(const WorldSpec& spec, const Placement& start);

  // The fewest steps the scouts, at `scouts` with `alive` items in play, would need
  // if they never blocked one another. At least 1: an episode only ends on a step.
  int bound(const std::vector<Cell>& scouts, uint32_t alive) const;
  // One relaxed plan that achieves it: per scout, the item indices it heads for, in order.
  std::vector<std::vector<int>> assignment(const std::vector<Cell>& scouts, uint32_t alive) const;

  // Steps from item `item` to `cell` around the guide (kUnreachable if none).
  int distance(int item, Cell cell) const {
    return from_item_[static_cast<size_t>(item)][static_cast<size_t>(cell_index(cell, grid_))];
  }

  static constexpr int kUnreachable = 1 << 20;
  static constexpr int kMaxRelaxedTreats = 12;
  static constexpr int kMaxRelaxedScouts = 16;

 private:
  struct Split;  // the min-max partition of treats among scouts, with its choices
  Split split_treats(const std::vector<Cell>& scouts, uint32_t alive) const;
  int route(Cell from, uint32_t subset) const;
  std::vector<int> route_order(Cell from, uint32_t subset) const;
  int between(int from_item, int to_item) const { return distance(from_item, item_cells_[static_cast<size_t>(to_item)]); }
  // best[mask]: the bottleneck when the goals 0..popcount(mask)-1 go to the scouts of
  // mask; chosen[mask]: the scout that takes the last of them.
  void bottleneck(const std::vector<Cell>& scouts, std::vector<int>& best, std::vector<int>& chosen) const;
  uint32_t bottleneck_mask(const std::vector<int>& best) const;

  Scenario scenario_;
  int grid_;
  int items_;
  std::vector<Cell> item_cells_;
  std::vector<std::vector<int>> from_item_;  // [item][cell]: grid distance
  std::vector<std::vector<int>> tour_;       // [subset][first]: shortest path from item `first` through all of subset
};

}  // namespace gs
