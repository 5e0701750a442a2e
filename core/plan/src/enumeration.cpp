#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "gs/plan/optimal.h"

namespace gs {

namespace {

constexpr int kUnsolved = -1;
constexpr double kMaxTransitionsPerConfiguration = 1 << 26;  // the successor table's entries
constexpr int kEnds = -2;  // a successor marker: this joint action ends the episode

// Where cell `index` goes under symmetry `s` of the square (bit 0: transpose,
// bit 1: flip the rows, bit 2: flip the columns; together the eight of the square).
int transformed(int index, int s, int grid) {
  int r = index / grid, c = index % grid;
  if (s & 1) std::swap(r, c);
  if (s & 2) r = grid - 1 - r;
  if (s & 4) c = grid - 1 - c;
  return r * grid + c;
}

// One item set and guide cell: the sorted item cells, then the guide's.
using Configuration = std::vector<int>;

Configuration transformed(const Configuration& config, int s, int grid) {
  Configuration image(config.size());
  for (size_t i = 0; i < config.size(); ++i) image[i] = transformed(config[i], s, grid);
  std::sort(image.begin(), image.end() - 1);
  return image;
}

// The number of distinct images of `config` if it is the least of them (the one
// solved for its class), else 0.
uint64_t class_size_if_representative(const Configuration& config, int grid) {
  std::set<Configuration> images;
  for (int s = 0; s < 8; ++s) images.insert(transformed(config, s, grid));
  return *images.begin() == config ? images.size() : 0;
}

// All scout placements of one configuration as states: index = sum of cell_i * N^i
// plus N^M * alive. Solves every state's optimum by layers back from the end.
class ConfigurationSolver {
 public:
  ConfigurationSolver(const WorldSpec& spec, const Configuration& config)
      : spec_(spec), cells_(spec.grid * spec.grid), guide_(config.back()), items_(config.begin(), config.end() - 1) {
    positions_ = 1;
    for (int s = 0; s < spec.scouts; ++s) positions_ *= static_cast<size_t>(cells_);
  }

  // Adds the optimum of every start (scouts on free cells, every item in play).
  void add_starts(LengthCounts& counts, uint64_t weight) {
    Placement start{cell_at(guide_, spec_.grid), {}, {}};
    for (int item : items_) start.items.push_back(cell_at(item, spec_.grid));
    const uint32_t every = all_alive(start);
    const size_t masks = spec_.scenario == Scenario::FindingTreat ? size_t{every} + 1 : 1;
    std::vector<int> length(positions_ * masks, kUnsolved);
    solve(start, masks, length);
    for (size_t p = 0; p < positions_; ++p) {
      const std::vector<Cell> scouts = scouts_at(p);
      if (!valid(scouts, every, start.items, true)) continue;
      const int steps = length[index(p, spec_.scenario == Scenario::FindingTreat ? every : 0)];
      if (steps == kUnsolved) throw std::runtime_error("enumeration: a placement no joint plan can end");
      counts.add(steps, weight);
    }
  }

 private:
  size_t index(size_t position, uint32_t alive) const { return position + positions_ * alive; }

  std::vector<Cell> scouts_at(size_t position) const {
    std::vector<Cell> scouts;
    for (int s = 0; s < spec_.scouts; ++s) {
      scouts.push_back(cell_at(static_cast<int>(position % static_cast<size_t>(cells_)), spec_.grid));
      position /= static_cast<size_t>(cells_);
    }
    return scouts;
  }

  // A state World can hold: scouts apart and off the guide; none on a treat in play
  // (it would have eaten it); at the start, none on any item.
  bool valid(const std::vector<Cell>& scouts, uint32_t alive, const std::vector<Cell>& items, bool at_start) const {
    const Cell guide = cell_at(guide_, spec_.grid);
    for (size_t i = 0; i < scouts.size(); ++i) {
      if (scouts[i] == guide) return false;
      for (size_t j = 0; j < i; ++j)
        if (scouts[i] == scouts[j]) return false;
      for (size_t k = 0; k < items.size(); ++k)
        if (scouts[i] == items[k] && (at_start || (spec_.scenario == Scenario::FindingTreat && (alive >> k & 1u))))
          return false;
    }
    return true;
  }

  void solve(const Placement& start, size_t masks, std::vector<int>& length) {
    const auto joints = joint_actions(spec_.scouts);
    Stepper stepper(spec_, start);
    const uint32_t every = all_alive(start);
    // successors[state * joints + j]: the state joint action j leads to, or kEnds.
    std::vector<int64_t> successors(length.size() * joints.size(), kUnsolved);
    std::vector<size_t> open;  // the states World can hold, not yet solved
    PlanState from, to;
    for (uint32_t alive = 0; alive < masks; ++alive) {
      if (spec_.scenario == Scenario::FindingTreat && alive == 0) continue;  // the episode is over
      from.alive = spec_.scenario == Scenario::FindingTreat ? alive : every;
      for (size_t p = 0; p < positions_; ++p) {
        from.scouts = scouts_at(p);
        if (!valid(from.scouts, from.alive, start.items, false)) continue;
        const size_t state = index(p, alive);
        open.push_back(state);
        for (size_t j = 0; j < joints.size(); ++j)
          successors[state * joints.size() + j] =
              stepper.step(from, joints[j], to) ? kEnds : static_cast<int64_t>(index(position_of(to.scouts), alive_index(to.alive)));
      }
    }
    // Layer d: the states one step from layer d - 1 (layer 0: the episode's end).
    for (int d = 1; !open.empty(); ++d) {
      std::vector<size_t> solved_now, still_open;
      for (size_t state : open) {
        bool reaches = false;
        for (size_t j = 0; j < joints.size() && !reaches; ++j) {
          const int64_t next = successors[state * joints.size() + j];
          reaches = d == 1 ? next == kEnds : next >= 0 && length[static_cast<size_t>(next)] == d - 1;
        }
        (reaches ? solved_now : still_open).push_back(state);
      }
      if (solved_now.empty()) break;  // the rest can never end
      for (size_t state : solved_now) length[state] = d;
      open = std::move(still_open);
    }
  }

  size_t position_of(const std::vector<Cell>& scouts) const {
    size_t position = 0;
    for (size_t s = scouts.size(); s-- > 0;) position = position * static_cast<size_t>(cells_) + static_cast<size_t>(cell_index(scouts[s], spec_.grid));
    return position;
  }
  uint32_t alive_index(uint32_t alive) const { return spec_.scenario == Scenario::FindingTreat ? alive : 0; }

  const WorldSpec& spec_;
  int cells_;
  int guide_;
  std::vector<int> items_;
  size_t positions_;
};

// The next T-subset of [0, n) in lexicographic order; false after the last.
bool next_combination(std::vector<int>& chosen, int n) {
  const int t = static_cast<int>(chosen.size());
  for (int i = t - 1; i >= 0; --i) {
    if (chosen[static_cast<size_t>(i)] < n - t + i) {
      ++chosen[static_cast<size_t>(i)];
      for (int j = i + 1; j < t; ++j) chosen[static_cast<size_t>(j)] = chosen[static_cast<size_t>(j - 1)] + 1;
      return true;
    }
  }
  return false;
}

double choose(int n, int k) {
  double c = 1;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return c;
}

}  // namespace

double enumeration_work(const WorldSpec& spec) {
  const int cells = spec.grid * spec.grid;
  const double configurations = choose(cells, spec.items) * (cells - spec.items);
  const double masks = spec.scenario == Scenario::FindingTreat ? std::pow(2.0, spec.items) : 1.0;
  return configurations * std::pow(cells, spec.scouts) * masks * std::pow(kActionCount, spec.scouts);
}

LengthCounts enumerate_optimal_lengths(const WorldSpec& spec, const std::function<void(uint64_t, uint64_t)>& progress) {
  const int cells = spec.grid * spec.grid;
  const double states = std::pow(cells, spec.scouts) * (spec.scenario == Scenario::FindingTreat ? std::pow(2.0, spec.items) : 1.0);
  if (states * std::pow(kActionCount, spec.scouts) > kMaxTransitionsPerConfiguration)
    throw std::invalid_argument("enumeration: " + std::to_string(static_cast<long long>(states)) +
                                " states per item set and guide cell are too many; sample instead");
  const auto total = static_cast<uint64_t>(choose(cells, spec.items) * (cells - spec.items));
  LengthCounts counts;
  uint64_t done = 0;
  std::vector<int> items(static_cast<size_t>(spec.items));
  for (int i = 0; i < spec.items; ++i) items[static_cast<size_t>(i)] = i;
  do {
    for (int guide = 0; guide < cells; ++guide) {
      if (std::find(items.begin(), items.end(), guide) != items.end()) continue;
      Configuration config = items;
      config.push_back(guide);
      if (const uint64_t weight = class_size_if_representative(config, spec.grid))
        ConfigurationSolver(spec, config).add_starts(counts, weight);
      if (progress) progress(++done, total);
    }
  } while (next_combination(items, cells));
  return counts;
}

}  // namespace gs
