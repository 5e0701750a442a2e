#pragma once
// What a world is (its shape and rules), not what state it is in. Every party may
// know the spec; only the env server and the guide ever see a world's state.
#include <cstdint>
#include <string>
#include <vector>

namespace gs {

enum class Scenario : uint8_t { FindingTreat, Spread };

const char* scenario_name(Scenario s);               // "finding_treat", "spread"
bool parse_scenario(const std::string& name, Scenario& out);

// Reward constants, as the seed's code computes them (seed-facts.md).
struct Rewards {
  int step = -1;                // every step, both scenarios
  int treat = 10;               // FindingTreat: per treat eaten this step
  int remaining = -2;           // FindingTreat: per treat still on the grid
  int collision = -2;           // Spread: per blocked scout move this step
  double distance = -10.0;      // Spread: times the summed distance to the nearest goal, truncated
  int done = 100;               // Spread: when every goal is held
};

struct WorldSpec {
  Scenario scenario = Scenario::FindingTreat;
  int grid = 5;    // K: the grid is K x K
  int scouts = 2;  // M
  int items = 2;   // T: treats (FindingTreat) or goals (Spread)
  Rewards rewards;

  // The report's two instances.
  static WorldSpec finding_treat() { return {Scenario::FindingTreat, 5, 2, 2, {}}; }
  static WorldSpec spread() { return {Scenario::Spread, 3, 2, 2, {}}; }
  static WorldSpec defaults(Scenario s) { return s == Scenario::Spread ? spread() : finding_treat(); }

  // Observation layout: (row, col) of the guide, each scout, then each item.
  int field_count() const { return 2 * (1 + scouts + items); }
  static constexpr int guide_field() { return 0; }
  static constexpr int scout_field(int scout_index) { return 2 + 2 * scout_index; }
  int item_field(int item_index) const { return 2 + 2 * scouts + 2 * item_index; }
};

// The limits the wire format imposes (one byte per coordinate, at most 64 fields).
constexpr int kMaxGrid = 255;
constexpr int kMaxFields = 64;

// Empty when the spec is valid; otherwise what is wrong, naming the key
// ("grid", "scouts", "items").
struct SpecError {
  std::string key;
  std::string message;
};
std::vector<SpecError> validate(const WorldSpec& spec);

// One observation: field_count() coordinates, each one byte.
using Fields = std::vector<uint8_t>;

}  // namespace gs
