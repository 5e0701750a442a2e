#include "gs/plan/prioritised.h"

#include <algorithm>
#include <numeric>

#include "gs/plan/relaxation.h"

namespace gs {

namespace {

// A scout's cells at t = 0, 1, ...; it stays on the last one afterwards.
using Trajectory = std::vector<int>;

int cell_at_time(const Trajectory& path, size_t t) { return path[std::min(t, path.size() - 1)]; }

struct PlannedScout {
  int id;
  Trajectory path;
};

// What the scouts planned so far do, seen from the scout `id` being planned, per
// time step and cell. Scouts move in id order, so a lower-id scout's cell after the
// step and a higher-id scout's cell before it are the ones that block a move.
class Reservations {
 public:
  Reservations(int cells, int id, const std::vector<PlannedScout>& planned, size_t horizon)
      : cells_(static_cast<size_t>(cells)),
        lower_after_(horizon + 2, std::vector<char>(cells_, 0)),
        higher_before_(horizon + 2, std::vector<char>(cells_, 0)),
        lower_enters_(horizon + 2, std::vector<char>(cells_, 0)),
        higher_enters_(horizon + 2, std::vector<char>(cells_, 0)),
        last_entry_(cells_, -1) {
    for (const PlannedScout& p : planned) {
      const bool lower = p.id < id;
      for (size_t t = 0; t <= horizon; ++t) {
        const auto before = static_cast<size_t>(cell_at_time(p.path, t));
        const auto after = static_cast<size_t>(cell_at_time(p.path, t + 1));
        (lower ? lower_after_[t][after] : higher_before_[t][before]) = 1;
        if (before == after) continue;
        (lower ? lower_enters_ : higher_enters_)[t][after] = 1;
        last_entry_[after] = std::max(last_entry_[after], static_cast<int>(t));
      }
    }
  }

  // May the scout stand on `cell` at time t? Not where a lower-id scout steps in
  // during step t (it moves first and would be blocked), nor where a higher-id one
  // stepped in during step t - 1.
  bool may_stand(size_t t, int cell) const {
    const auto c = static_cast<size_t>(cell);
    return !lower_enters_[t][c] && (t == 0 || !higher_enters_[t - 1][c]);
  }
  // May it step into `cell` during step t?
  bool may_enter(size_t t, int cell) const {
    const auto c = static_cast<size_t>(cell);
    return !lower_after_[t][c] && !higher_before_[t][c];
  }
  // May it stay on `cell` from time t on, for good?
  bool may_rest(size_t t, int cell) const { return static_cast<int>(t) > last_entry_[static_cast<size_t>(cell)]; }

 private:
  size_t cells_;
  std::vector<std::vector<char>> lower_after_, higher_before_, lower_enters_, higher_enters_;
  std::vector<int> last_entry_;
};

// The earliest space-time path for scout `id` from `start` through `waypoints` in
// order, to a cell it may rest on: the last waypoint itself when `hold_last` (a
// Spread goal must be held), else any; walls: the guide and the unplanned scouts.
std::optional<Trajectory> plan_scout(int grid, int id, int start, const std::vector<int>& waypoints, bool hold_last,
                                     const std::vector<char>& walls, const std::vector<PlannedScout>& planned) {
  const int cells = grid * grid;
  size_t longest = 1;
  for (const PlannedScout& p : planned) longest = std::max(longest, p.path.size());
  const size_t horizon = longest + (waypoints.size() + 2) * static_cast<size_t>(cells);
  const Reservations reserved(cells, id, planned, horizon);
  const int stages = static_cast<int>(waypoints.size()) + 1;
  auto code = [&](int cell, int stage) { return cell * stages + stage; };
  auto next_stage = [&](int cell, int stage) {
    return stage < stages - 1 && waypoints[static_cast<size_t>(stage)] == cell ? stage + 1 : stage;
  };
  // parent[t][code]: the state at t - 1 it was reached from; -1: not reached.
  std::vector<std::vector<int>> parent(1, std::vector<int>(static_cast<size_t>(cells * stages), -1));
  if (!reserved.may_stand(0, start)) return std::nullopt;  // one planned earlier steps in at once
  auto may_finish = [&](size_t t, int state) {
    const int cell = state / stages;
    return state % stages == stages - 1 && (!hold_last || waypoints.empty() || cell == waypoints.back()) &&
           reserved.may_rest(t, cell);
  };
  std::vector<int> layer{code(start, next_stage(start, 0))};
  parent[0][static_cast<size_t>(layer[0])] = layer[0];
  for (size_t t = 0; t <= horizon && !layer.empty(); ++t) {
    for (int state : layer) {
      if (!may_finish(t, state)) continue;
      Trajectory path(t + 1);
      for (size_t back = t + 1; back-- > 0;) {
        path[back] = state / stages;
        state = parent[back][static_cast<size_t>(state)];
      }
      return path;
    }
    parent.emplace_back(static_cast<size_t>(cells * stages), -1);
    std::vector<int> next;
    for (int state : layer) {
      const Cell here = cell_at(state / stages, grid);
      for (int a = 0; a < kActionCount; ++a) {
        const auto there = moved(here, action_from_index(a), grid);
        if (!there) continue;
        const int target = cell_index(*there, grid);
        const bool moves = a != action_index(Action::Stay);
        if (moves && (walls[static_cast<size_t>(target)] || !reserved.may_enter(t, target))) continue;
        if (!reserved.may_stand(t + 1, target)) continue;
        const int reached = code(target, next_stage(target, state % stages));
        int& from = parent[t + 1][static_cast<size_t>(reached)];
        if (from >= 0) continue;
        from = state;
        next.push_back(reached);
      }
    }
    layer = std::move(next);
  }
  return std::nullopt;
}

Action action_between(Cell from, Cell to) {
  if (to.row < from.row) return Action::Up;
  if (to.row > from.row) return Action::Down;
  if (to.col < from.col) return Action::Left;
  if (to.col > from.col) return Action::Right;
  return Action::Stay;
}

// Plans every scout in `order`; nothing if one of them finds no path. With
// `wait_for_unplanned`, the scouts not planned yet are walls on their start cells
// (they can always keep still there); without, those planned first pass through
// them and the later ones must get out of the way in time.
std::optional<std::vector<Trajectory>> plan_in_order(const WorldSpec& spec, const Placement& start,
                                                     const std::vector<std::vector<int>>& waypoints,
                                                     const std::vector<int>& order, bool wait_for_unplanned) {
  const int grid = spec.grid;
  std::vector<PlannedScout> planned;
  std::vector<char> walls(static_cast<size_t>(grid * grid), 0);
  walls[static_cast<size_t>(cell_index(start.guide, grid))] = 1;
  if (wait_for_unplanned)
    for (Cell s : start.scouts) walls[static_cast<size_t>(cell_index(s, grid))] = 1;
  for (int id : order) {
    const int from = cell_index(start.scouts[static_cast<size_t>(id)], grid);
    walls[static_cast<size_t>(from)] = 0;  // planned now: the others see it through its reservations
    auto path = plan_scout(grid, id, from, waypoints[static_cast<size_t>(id)], spec.scenario == Scenario::Spread,
                           walls, planned);
    if (!path) return std::nullopt;
    planned.push_back({id, std::move(*path)});
  }
  std::vector<Trajectory> paths(start.scouts.size());
  for (PlannedScout& p : planned) paths[static_cast<size_t>(p.id)] = std::move(p.path);
  return paths;
}

// Runs the trajectories through World until the episode ends.
std::optional<ConstructedPlan> run_through_world(const WorldSpec& spec, const Placement& start,
                                                 const std::vector<Trajectory>& paths) {
  size_t length = 0;
  for (const Trajectory& p : paths) length = std::max(length, p.size() - 1);
  Stepper stepper(spec, start);
  PlanState state{start.scouts, all_alive(start)}, next;
  ConstructedPlan plan;
  for (size_t t = 0; t < length; ++t) {
    std::vector<Action> joint;
    for (const Trajectory& p : paths)
      joint.push_back(action_between(cell_at(cell_at_time(p, t), spec.grid), cell_at(cell_at_time(p, t + 1), spec.grid)));
    const bool done = stepper.step(state, joint, next);
    plan.collisions += stepper.last_collisions();
    plan.steps.push_back(std::move(joint));
    if (done) return plan;
    state = next;
  }
  return std::nullopt;
}

// The priority orders tried: the longest relaxed route first, id order, reverse id order.
std::vector<std::vector<int>> priority_orders(const Placement& start, const Relaxation& relaxation,
                                              const std::vector<std::vector<int>>& heading) {
  std::vector<int> route_length(start.scouts.size(), 0);
  for (size_t s = 0; s < heading.size(); ++s) {
    Cell at = start.scouts[s];
    for (int item : heading[s]) {
      route_length[s] += relaxation.distance(item, at);
      at = start.items[static_cast<size_t>(item)];
    }
  }
  std::vector<int> ids(start.scouts.size());
  std::iota(ids.begin(), ids.end(), 0);
  std::vector<int> longest_first = ids;
  std::stable_sort(longest_first.begin(), longest_first.end(),
                   [&](int a, int b) { return route_length[static_cast<size_t>(a)] > route_length[static_cast<size_t>(b)]; });
  std::vector<std::vector<int>> orders{longest_first, ids, {ids.rbegin(), ids.rend()}};
  std::sort(orders.begin(), orders.end());
  orders.erase(std::unique(orders.begin(), orders.end()), orders.end());
  return orders;
}

}  // namespace

std::optional<ConstructedPlan> constructed_plan(const WorldSpec& spec, const Placement& start, size_t good_enough) {
  const Relaxation relaxation(spec, start);
  const std::vector<std::vector<int>> heading = relaxation.assignment(start.scouts, all_alive(start));
  std::vector<std::vector<int>> waypoints(heading.size());
  for (size_t s = 0; s < heading.size(); ++s)
    for (int item : heading[s]) waypoints[s].push_back(cell_index(start.items[static_cast<size_t>(item)], spec.grid));
  std::optional<ConstructedPlan> best;
  for (const std::vector<int>& order : priority_orders(start, relaxation, heading))
    for (bool wait_for_unplanned : {true, false}) {
      const auto paths = plan_in_order(spec, start, waypoints, order, wait_for_unplanned);
      if (!paths) continue;
      auto plan = run_through_world(spec, start, *paths);
      if (plan && (!best || plan->steps.size() < best->steps.size())) best = std::move(plan);
      if (best && best->steps.size() <= good_enough) return best;
    }
  return best;
}

}  // namespace gs
