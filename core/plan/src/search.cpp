#include "gs/plan/optimal.h"

#include <climits>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "gs/plan/relaxation.h"

namespace gs {

uint64_t LengthCounts::total() const {
  uint64_t n = 0;
  for (const auto& [length, times] : count) n += times;
  return n;
}

double LengthCounts::mean() const {
  double sum = 0;
  for (const auto& [length, times] : count) sum += static_cast<double>(length) * static_cast<double>(times);
  return total() == 0 ? 0.0 : sum / static_cast<double>(total());
}

double LengthCounts::ci95() const {
  const auto n = static_cast<double>(total());
  if (n < 2) return 0.0;
  const double m = mean();
  double squares = 0;
  for (const auto& [length, times] : count) squares += static_cast<double>(times) * (length - m) * (length - m);
  return 1.96 * std::sqrt(squares / (n - 1) / n);
}

namespace {

// A plan state as one 64-bit key: each scout's cell index, then the alive bits.
class StateKey {
 public:
  StateKey(const WorldSpec& spec, int items) : grid_(spec.grid) {
    while ((1 << bits_) < spec.grid * spec.grid) ++bits_;
    if (bits_ * spec.scouts + items > 64)
      throw std::invalid_argument("exact search: " + std::to_string(spec.scouts) + " scouts and " +
                                  std::to_string(items) + " items on a " + std::to_string(spec.grid) +
                                  "-grid do not fit a 64-bit state key");
  }
  uint64_t operator()(const PlanState& s) const {
    uint64_t key = s.alive;
    for (Cell c : s.scouts) key = key << bits_ | static_cast<uint64_t>(cell_index(c, grid_));
    return key;
  }

 private:
  int grid_;
  int bits_ = 1;
};

struct OpenNode {
  int f;  // steps so far + the relaxation's bound on the rest
  int g;  // steps so far
  size_t state;
  // The queue pops the least f first and, among equal f, the deepest: on the many
  // ties of a tight bound it then runs straight to a goal.
  bool operator<(const OpenNode& other) const { return f != other.f ? f > other.f : g < other.g; }
};

}  // namespace

int optimal_length(const WorldSpec& spec, const Placement& start, int known_length) {
  Stepper stepper(spec, start);
  const Relaxation relaxation(spec, start);
  const StateKey key(spec, static_cast<int>(start.items.size()));
  const auto joints = joint_actions(spec.scouts);
  int best = known_length > 0 ? known_length : INT_MAX;
  std::vector<PlanState> states{{start.scouts, all_alive(start)}};
  std::unordered_map<uint64_t, int> fewest_steps{{key(states[0]), 0}};
  std::priority_queue<OpenNode> open;
  open.push({relaxation.bound(states[0].scouts, states[0].alive), 0, 0});
  PlanState child;
  while (!open.empty() && open.top().f < best) {
    const OpenNode node = open.top();
    open.pop();
    const PlanState state = states[node.state];
    if (fewest_steps[key(state)] < node.g) continue;  // reached by a shorter path since it was queued
    const int g = node.g + 1;
    for (const auto& joint : joints) {
      if (stepper.step(state, joint, child)) {
        best = std::min(best, g);
        continue;
      }
      const auto [seen, fresh] = fewest_steps.try_emplace(key(child), g);
      if (!fresh) {
        if (seen->second <= g) continue;
        seen->second = g;
      }
      const int f = g + relaxation.bound(child.scouts, child.alive);
      if (f >= best) continue;
      states.push_back(child);
      open.push({f, g, states.size() - 1});
    }
  }
  if (best == INT_MAX) throw std::runtime_error("exact search: no joint plan ends this episode");
  return best;
}

}  // namespace gs
