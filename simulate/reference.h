#pragma once
// What gs-eval plays for a run in one process: each episode's length, return and
// play digest, the episodes a fault-free schedule must reproduce exactly.
#include <cstdint>
#include <vector>

#include "schedule.h"

namespace gs::simulate {

struct ReferenceEpisode {
  int steps = 0;
  long team_return = 0;
  uint64_t digest = 0;
};

std::vector<ReferenceEpisode> reference_episodes(const RunSpec& run);

}  // namespace gs::simulate
