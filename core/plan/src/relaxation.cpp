#include "gs/plan/relaxation.h"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <string>

namespace gs {

namespace {

constexpr int kInfinite = 1 << 28;  // above any sum of kUnreachable distances

// Shortest paths from `source` to every cell, four-connected, never through `wall`.
std::vector<int> grid_distances(Cell source, Cell wall, int grid) {
  std::vector<int> distance(static_cast<size_t>(grid * grid), Relaxation::kUnreachable);
  std::deque<Cell> queue{source};
  distance[static_cast<size_t>(cell_index(source, grid))] = 0;
  while (!queue.empty()) {
    const Cell here = queue.front();
    queue.pop_front();
    const int next = distance[static_cast<size_t>(cell_index(here, grid))] + 1;
    for (int a = 0; a < kActionCount - 1; ++a) {
      const auto there = moved(here, action_from_index(a), grid);
      if (!there || *there == wall) continue;
      int& d = distance[static_cast<size_t>(cell_index(*there, grid))];
      if (d <= next) continue;
      d = next;
      queue.push_back(*there);
    }
  }
  return distance;
}

bool has(uint32_t set, int i) { return (set >> i & 1u) != 0; }
uint32_t without(uint32_t set, int i) { return set & ~(1u << i); }
int popcount(uint32_t set) { return __builtin_popcount(set); }

}  // namespace

// makespan[i][S]: the best longest route when scouts 0..i-1 share the treats S;
// share[i][S]: the part of S that scout i-1 takes in it.
struct Relaxation::Split {
  std::vector<std::vector<int>> makespan;
  std::vector<std::vector<uint32_t>> share;
};

Relaxation::Relaxation(const WorldSpec& spec, const Placement& start)
    : scenario_(spec.scenario), grid_(spec.grid), items_(static_cast<int>(start.items.size())), item_cells_(start.items) {
  const int scouts = static_cast<int>(start.scouts.size());
  if (scenario_ == Scenario::FindingTreat && items_ > kMaxRelaxedTreats)
    throw std::invalid_argument("relaxation: at most " + std::to_string(kMaxRelaxedTreats) + " treats, got " +
                                std::to_string(items_));
  if (scenario_ == Scenario::Spread && scouts > kMaxRelaxedScouts)
    throw std::invalid_argument("relaxation: at most " + std::to_string(kMaxRelaxedScouts) + " scouts, got " +
                                std::to_string(scouts));
  if (scenario_ == Scenario::Spread && items_ > scouts)
    throw std::invalid_argument("Spread with " + std::to_string(items_) + " goals and " + std::to_string(scouts) +
                                " scouts never ends: every goal must be held at once");
  for (Cell item : start.items) from_item_.push_back(grid_distances(item, start.guide, grid_));
  if (scenario_ != Scenario::FindingTreat) return;
  // Held-Karp over subsets: tour_[S][f] = the shortest path that starts at treat f
  // and visits every treat of S.
  const auto subsets = static_cast<size_t>(1u << items_);
  tour_.assign(subsets, std::vector<int>(static_cast<size_t>(items_), kInfinite));
  for (uint32_t set = 1; set < subsets; ++set)
    for (int first = 0; first < items_; ++first) {
      if (!has(set, first)) continue;
      const uint32_t rest = without(set, first);
      int best = rest == 0 ? 0 : kInfinite;
      for (int next = 0; next < items_; ++next)
        if (has(rest, next)) best = std::min(best, between(first, next) + tour_[rest][static_cast<size_t>(next)]);
      tour_[set][static_cast<size_t>(first)] = best;
    }
}

int Relaxation::route(Cell from, uint32_t subset) const {
  if (subset == 0) return 0;
  int best = kInfinite;
  for (int first = 0; first < items_; ++first)
    if (has(subset, first)) best = std::min(best, distance(first, from) + tour_[subset][static_cast<size_t>(first)]);
  return best;
}

std::vector<int> Relaxation::route_order(Cell from, uint32_t subset) const {
  // Walk the Held-Karp table back: each next treat is one that keeps the rest optimal.
  std::vector<int> order;
  int at = -1;
  int left = route(from, subset);
  while (subset != 0) {
    for (int next = 0; next < items_; ++next) {
      if (!has(subset, next)) continue;
      const int leg = at < 0 ? distance(next, from) : between(at, next);
      if (leg + tour_[subset][static_cast<size_t>(next)] != left) continue;
      order.push_back(next);
      left = tour_[subset][static_cast<size_t>(next)];
      subset = without(subset, next);
      at = next;
      break;
    }
  }
  return order;
}

Relaxation::Split Relaxation::split_treats(const std::vector<Cell>& scouts, uint32_t alive) const {
  const auto subsets = static_cast<size_t>(1u << items_);
  Split split;
  split.makespan.assign(scouts.size() + 1, std::vector<int>(subsets, kInfinite));
  split.share.assign(scouts.size() + 1, std::vector<uint32_t>(subsets, 0));
  split.makespan[0][0] = 0;
  std::vector<int> cost(subsets);
  for (size_t i = 1; i <= scouts.size(); ++i) {
    for (uint32_t part = alive;; part = (part - 1) & alive) {
      cost[part] = route(scouts[i - 1], part);
      if (part == 0) break;
    }
    // Every subset S of the treats in play, and every share of it this scout takes.
    for (uint32_t set = alive;; set = (set - 1) & alive) {
      int& best = split.makespan[i][set];
      for (uint32_t part = set;; part = (part - 1) & set) {
        const int makespan = std::max(cost[part], split.makespan[i - 1][set & ~part]);
        if (makespan < best) {
          best = makespan;
          split.share[i][set] = part;
        }
        if (part == 0) break;
      }
      if (set == 0) break;
    }
  }
  return split;
}

void Relaxation::bottleneck(const std::vector<Cell>& scouts, std::vector<int>& best, std::vector<int>& chosen) const {
  const auto masks = static_cast<size_t>(1u << scouts.size());
  best.assign(masks, kInfinite);
  chosen.assign(masks, -1);
  best[0] = 0;
  for (uint32_t mask = 1; mask < masks; ++mask) {
    const int goal = popcount(mask) - 1;
    if (goal >= items_) continue;
    for (int s = 0; s < static_cast<int>(scouts.size()); ++s) {
      if (!has(mask, s)) continue;
      const int value = std::max(best[without(mask, s)], distance(goal, scouts[static_cast<size_t>(s)]));
      if (value < best[mask]) {
        best[mask] = value;
        chosen[mask] = s;
      }
    }
  }
}

uint32_t Relaxation::bottleneck_mask(const std::vector<int>& best) const {
  uint32_t argmin = 0;
  for (uint32_t mask = 0; mask < best.size(); ++mask)
    if (popcount(mask) == items_ && (argmin == 0 || best[mask] < best[argmin])) argmin = mask;
  return argmin;
}

int Relaxation::bound(const std::vector<Cell>& scouts, uint32_t alive) const {
  int value = 0;
  if (scenario_ == Scenario::FindingTreat) {
    value = split_treats(scouts, alive).makespan[scouts.size()][alive];
  } else {
    std::vector<int> best, chosen;
    bottleneck(scouts, best, chosen);
    value = best[bottleneck_mask(best)];
  }
  return std::max(1, value);
}

std::vector<std::vector<int>> Relaxation::assignment(const std::vector<Cell>& scouts, uint32_t alive) const {
  std::vector<std::vector<int>> heading(scouts.size());
  if (scenario_ == Scenario::FindingTreat) {
    const Split split = split_treats(scouts, alive);
    uint32_t set = alive;
    for (size_t i = scouts.size(); i >= 1; --i) {
      const uint32_t part = split.share[i][set];
      heading[i - 1] = route_order(scouts[i - 1], part);
      set &= ~part;
    }
    return heading;
  }
  std::vector<int> best, chosen;
  bottleneck(scouts, best, chosen);
  for (uint32_t mask = bottleneck_mask(best); mask != 0;) {
    const int s = chosen[mask];
    heading[static_cast<size_t>(s)] = {popcount(mask) - 1};
    mask = without(mask, s);
  }
  return heading;
}

}  // namespace gs
