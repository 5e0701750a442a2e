#include "gs/world/rules.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gs/base/rng.h"  // hash_combine (the play digest)

namespace gs {

namespace {

WorldSpec checked(const WorldSpec& spec) {
  const auto errors = validate(spec);
  if (!errors.empty()) throw std::invalid_argument(errors.front().key + ": " + errors.front().message);
  return spec;
}

}  // namespace

WorldRules::WorldRules(const WorldSpec& spec)
    : spec_(checked(spec)),
      scouts_(static_cast<size_t>(spec.scouts)),
      items_(static_cast<size_t>(spec.items)),
      alive_(static_cast<size_t>(spec.items), 1) {}

void WorldRules::place(Cell guide, const std::vector<Cell>& scouts, const std::vector<Cell>& items) {
  const bool eaten_allowed = spec_.scenario == Scenario::FindingTreat;
  const int n = static_cast<int>(items.size());
  if (static_cast<int>(scouts.size()) != spec_.scouts || n > spec_.items || (n < spec_.items && !eaten_allowed))
    throw std::invalid_argument("place: expected " + std::to_string(spec_.scouts) + " scouts and " +
                                (eaten_allowed ? "at most " : "") + std::to_string(spec_.items) + " items");
  std::vector<Cell> agents{guide};
  agents.insert(agents.end(), scouts.begin(), scouts.end());
  auto check_apart = [&](const std::vector<Cell>& cells, const char* what) {
    for (size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].row >= spec_.grid || cells[i].col >= spec_.grid)
        throw std::invalid_argument(std::string("place: ") + what + " " + std::to_string(i) + " is off the grid");
      for (size_t j = 0; j < i; ++j)
        if (cells[i] == cells[j])
          throw std::invalid_argument(std::string("place: ") + what + "s " + std::to_string(j) + " and " +
                                      std::to_string(i) + " share a cell");
    }
  };
  check_apart(agents, "agent");
  check_apart(items, "item");
  // A scout may hold a goal, but not stand on an uneaten treat (it would have
  // eaten it); the guide never stands on an item (items are placed first).
  for (size_t a = 0; a < agents.size(); ++a)
    for (Cell item : items)
      if (agents[a] == item && (a == 0 || spec_.scenario == Scenario::FindingTreat))
        throw std::invalid_argument("place: agent " + std::to_string(a) + " stands on an item");
  guide_ = guide;
  scouts_ = scouts;
  std::copy(items.begin(), items.end(), items_.begin());
  begin_episode();
  for (size_t i = items.size(); i < items_.size(); ++i) {
    items_[i] = Cell{};
    alive_[i] = 0;
  }
  remaining_ = n;
}

void WorldRules::begin_episode() {
  std::fill(alive_.begin(), alive_.end(), 1);
  remaining_ = spec_.items;
  steps_ = 0;
  play_digest_ = 0;
  done_ = false;
}

bool WorldRules::agent_at(Cell c) const {
  return c == guide_ || std::find(scouts_.begin(), scouts_.end(), c) != scouts_.end();
}

int WorldRules::item_at(Cell c) const {
  for (size_t i = 0; i < items_.size(); ++i)
    if (alive_[i] && items_[i] == c) return static_cast<int>(i);
  return -1;
}

StepOutcome WorldRules::step(const std::vector<Action>& scout_actions) {
  if (done_) throw std::logic_error("World::step: the episode is over; place() or reset() a new one");
  if (static_cast<int>(scout_actions.size()) != spec_.scouts)
    throw std::invalid_argument("World::step: " + std::to_string(scout_actions.size()) + " actions for " +
                                std::to_string(spec_.scouts) + " scouts");
  for (Action a : scout_actions) play_digest_ = hash_combine(play_digest_, static_cast<uint64_t>(a));
  play_digest_ = hash_combine(play_digest_, kActionCount);  // the step's end: a joint action is not its neighbours'
  StepOutcome out;
  for (size_t i = 0; i < scouts_.size(); ++i) {
    const Action a = scout_actions[i];
    if (a == Action::Stay) continue;
    const auto target = moved(scouts_[i], a, spec_.grid);
    if (!target || agent_at(*target)) {
      ++out.collisions;
      continue;
    }
    scouts_[i] = *target;
    if (spec_.scenario == Scenario::FindingTreat) {
      const int item = item_at(*target);
      if (item >= 0) {
        alive_[static_cast<size_t>(item)] = 0;
        --remaining_;
        ++out.eaten;
      }
    }
  }
  ++steps_;
  if (spec_.scenario == Scenario::FindingTreat) {
    done_ = remaining_ == 0;
    out.reward = finding_treat_reward(out.eaten);
  } else {
    done_ = all_goals_held();
    out.reward = spread_reward(out.collisions, done_);
  }
  out.done = done_;
  return out;
}

int WorldRules::finding_treat_reward(int eaten) const {
  const Rewards& r = spec_.rewards;
  return r.treat * eaten + r.step + r.remaining * remaining_;
}

bool WorldRules::all_goals_held() const {
  for (Cell goal : items_)
    if (!agent_at(goal)) return false;
  return true;
}

int WorldRules::spread_reward(int collisions, bool done) const {
  const Rewards& r = spec_.rewards;
  double distance = 0.0;
  for (Cell s : scouts_) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Cell goal : items_) nearest = std::min(nearest, euclidean(s, goal));
    distance += nearest;
  }
  return r.step + r.collision * collisions + static_cast<int>(r.distance * distance) + (done ? r.done : 0);
}

void WorldRules::observe(Fields& out) const {
  out.assign(static_cast<size_t>(spec_.field_count()), 0);
  size_t k = 0;
  auto put = [&](Cell c) {
    out[k++] = c.row;
    out[k++] = c.col;
  };
  put(guide_);
  for (Cell s : scouts_) put(s);
  for (size_t i = 0; i < items_.size(); ++i)
    if (alive_[i]) put(items_[i]);
}

std::vector<Cell> WorldRules::items() const {
  std::vector<Cell> live;
  for (size_t i = 0; i < items_.size(); ++i)
    if (alive_[i]) live.push_back(items_[i]);
  return live;
}

std::string digest_hex(uint64_t digest) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest));
  return text;
}

std::string WorldRules::render() const {
  const auto k = static_cast<size_t>(spec_.grid);
  std::vector<std::string> cell(k * k, ".");
  auto index = [k](Cell c) { return static_cast<size_t>(c.row) * k + c.col; };
  for (size_t i = 0; i < items_.size(); ++i)
    if (alive_[i]) cell[index(items_[i])] = spec_.scenario == Scenario::Spread ? "O" : "T";
  cell[index(guide_)] = "G";
  for (size_t i = 0; i < scouts_.size(); ++i) cell[index(scouts_[i])] = std::to_string(i + 1);
  std::ostringstream s;
  for (size_t r = 0; r < k; ++r) {
    s << " | ";
    for (size_t c = 0; c < k; ++c) s << cell[r * k + c] << ' ';
    s << '\n';
  }
  s << std::string(k * 2 + 3, '-') << '\n';
  s << (spec_.scenario == Scenario::Spread ? "Goals held: " : "Treats: ");
  if (spec_.scenario == Scenario::Spread) {
    int held = 0;
    for (Cell g : items_) held += agent_at(g) ? 1 : 0;
    s << held << "/" << items_.size();
  } else {
    s << remaining_;
  }
  s << "\n" << (spec_.scenario == Scenario::Spread ? "Goal Pos:" : "Treat Pos:");
  for (Cell c : items()) s << " (" << int(c.row) << "," << int(c.col) << ")";
  s << '\n';
  return s.str();
}

}  // namespace gs
