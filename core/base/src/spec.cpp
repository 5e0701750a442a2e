#include "gs/base/spec.h"

namespace gs {

const char* scenario_name(Scenario s) {
  return s == Scenario::Spread ? "spread" : "finding_treat";
}

bool parse_scenario(const std::string& name, Scenario& out) {
  if (name == "finding_treat") {
    out = Scenario::FindingTreat;
    return true;
  }
  if (name == "spread") {
    out = Scenario::Spread;
    return true;
  }
  return false;
}

std::vector<SpecError> validate(const WorldSpec& spec) {
  std::vector<SpecError> errors;
  if (spec.grid < 1 || spec.grid > kMaxGrid)
    errors.push_back({"grid", "must be in [1, " + std::to_string(kMaxGrid) + "], got " +
                                  std::to_string(spec.grid)});
  if (spec.scouts < 1) errors.push_back({"scouts", "must be at least 1, got " + std::to_string(spec.scouts)});
  if (spec.items < 1) errors.push_back({"items", "must be at least 1, got " + std::to_string(spec.items)});
  if (!errors.empty()) return errors;
  // In 64 bits: a count read from a bad file may be near INT_MAX, where field_count() overflows.
  if (2 * (1 + static_cast<long>(spec.scouts) + spec.items) > kMaxFields)
    errors.push_back({"scouts", "scouts + items must be at most " + std::to_string(kMaxFields / 2 - 1) +
                                    " (one frame carries " + std::to_string(kMaxFields) + " coordinates)"});
  const long cells = static_cast<long>(spec.grid) * spec.grid;
  const long needed = 1L + spec.scouts + spec.items;
  if (cells < needed)
    errors.push_back({"grid", "a " + std::to_string(spec.grid) + "x" + std::to_string(spec.grid) +
                                  " grid has " + std::to_string(cells) + " cells but the guide, " +
                                  std::to_string(spec.scouts) + " scouts and " + std::to_string(spec.items) +
                                  " items need " + std::to_string(needed)});
  return errors;
}

}  // namespace gs
