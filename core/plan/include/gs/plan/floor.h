#pragma once
// The floor: the expected minimal episode length over the evaluation's start
// distribution, with full information and central planning. No policy, however it
// communicates, can do better on average.
//   exact-enumeration: every placement, with its exact probability (small worlds);
//   exact-sampled:     the first N evaluation placements of a seed, each solved exactly;
//   bounds:            the same placements, each between the relaxation (a proven lower
//                      bound) and a constructed plan run through World (a proven upper
//                      bound); exact only where the two meet.
#include <cstdint>
#include <functional>
#include <string>

#include "gs/plan/optimal.h"

namespace gs {

enum class FloorMethod : uint8_t { ExactEnumeration, ExactSampled, Bounds };

const char* floor_method_name(FloorMethod m);  // "exact-enumeration", "exact-sampled", "bounds"
bool parse_floor_method(const std::string& name, FloorMethod& out);
// The most exact method whose cost the world allows.
FloorMethod default_floor_method(const WorldSpec& spec);

struct FloorSpec {
  FloorMethod method = FloorMethod::ExactSampled;
  uint64_t placements = 2000;  // sampled and bounds: evaluation episodes 0..placements-1
  uint64_t seed = 1;           // their seed (SeedStream::Eval, as gs-eval draws them)
};

struct FloorProgress {
  uint64_t done = 0;
  uint64_t total = 0;  // placements, or (item set, guide) configurations when enumerating
  double seconds = 0;
};

struct FloorResult {
  FloorMethod method = FloorMethod::ExactSampled;
  uint64_t placements = 0;
  LengthCounts optimum;       // the exact methods: each placement's minimal length
  LengthCounts lower, upper;  // sampled and bounds: the relaxation, the constructed plan
  uint64_t meet = 0;          // placements where lower == upper (their optimum is then known)
  uint64_t unplanned = 0;     // placements with no constructed plan (no upper bound counted)
  double seconds = 0;
};

// Throws std::invalid_argument for a world whose episodes can never end, or one
// too large for the method asked for.
FloorResult compute_floor(const WorldSpec& spec, const FloorSpec& floor,
                          const std::function<void(const FloorProgress&)>& progress = {});

}  // namespace gs
