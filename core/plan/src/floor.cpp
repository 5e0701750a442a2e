#include "gs/plan/floor.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "gs/base/rng.h"
#include "gs/plan/prioritised.h"
#include "gs/plan/relaxation.h"

namespace gs {

namespace {

// Beyond these, one method would take hours on one core.
constexpr double kMaxEnumerationSteps = 2e8;
constexpr int kMaxExactScouts = 4;  // 625 joint moves per A* expansion

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void sample_placements(const WorldSpec& spec, const FloorSpec& floor, FloorResult& result,
                       const std::function<void(const FloorProgress&)>& progress, Clock::time_point began) {
  const bool exact = floor.method == FloorMethod::ExactSampled;
  for (uint64_t i = 0; i < floor.placements; ++i) {
    const Placement start = drawn_placement(spec, episode_seed(SeedStream::Eval, floor.seed, i));
    const int lower = Relaxation(spec, start).bound(start.scouts, all_alive(start));
    result.lower.add(lower);
    const auto plan = constructed_plan(spec, start);
    const int upper = plan ? static_cast<int>(plan->steps.size()) : 0;
    if (plan) {
      result.upper.add(upper);
      result.meet += upper == lower ? 1 : 0;
    } else {
      ++result.unplanned;
    }
    if (exact) result.optimum.add(upper == lower ? upper : optimal_length(spec, start, upper));
    ++result.placements;
    if (progress) progress({i + 1, floor.placements, seconds_since(began)});
  }
}

}  // namespace

const char* floor_method_name(FloorMethod m) {
  switch (m) {
    case FloorMethod::ExactEnumeration: return "exact-enumeration";
    case FloorMethod::ExactSampled: return "exact-sampled";
    case FloorMethod::Bounds: return "bounds";
  }
  return "?";
}

bool parse_floor_method(const std::string& name, FloorMethod& out) {
  for (FloorMethod m : {FloorMethod::ExactEnumeration, FloorMethod::ExactSampled, FloorMethod::Bounds})
    if (name == floor_method_name(m)) {
      out = m;
      return true;
    }
  return false;
}

FloorMethod default_floor_method(const WorldSpec& spec) {
  // Symmetry solves about one configuration in eight.
  if (enumeration_work(spec) / 8 <= kMaxEnumerationSteps) return FloorMethod::ExactEnumeration;
  if (spec.scouts <= kMaxExactScouts) return FloorMethod::ExactSampled;
  return FloorMethod::Bounds;
}

FloorResult compute_floor(const WorldSpec& spec, const FloorSpec& floor,
                          const std::function<void(const FloorProgress&)>& progress) {
  if (spec.scenario == Scenario::Spread && spec.items > spec.scouts)
    throw std::invalid_argument("Spread with " + std::to_string(spec.items) + " goals and " +
                                std::to_string(spec.scouts) +
                                " scouts never ends (every goal must be held at once, each by its own scout)");
  const Clock::time_point began = Clock::now();
  FloorResult result;
  result.method = floor.method;
  if (floor.method == FloorMethod::ExactEnumeration) {
    result.optimum = enumerate_optimal_lengths(spec, [&](uint64_t done, uint64_t total) {
      if (progress) progress({done, total, seconds_since(began)});
    });
    result.placements = result.optimum.total();
  } else {
    sample_placements(spec, floor, result, progress, began);
  }
  result.seconds = seconds_since(began);
  return result;
}

}  // namespace gs
