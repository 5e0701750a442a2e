#pragma once
// What one simulated schedule runs: the run every schedule of a batch shares (the
// config, the mode, the processes' settings) and the seed and fault kind that make
// this schedule the one it is. Everything else (each message's delay, which node
// crashes at which event, ...) is drawn from the seed, so a seed replays exactly.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/config/config.h"
#include "gs/sim/modes.h"
#include "machine.h"

namespace gs::simulate {

using node::Time;
inline double seconds_of(Time t) { return std::chrono::duration<double>(t).count(); }

enum class Fault : uint8_t {
  None,        // random delays only: every writer's order kept, readers' interleavings explored
  Spikes,      // some messages late by up to 3 s (a slow party, a congested link)
  Duplicates,  // some samples delivered twice
  Crash,       // one node crashes at a random event and restarts (from its journal or memory)
  Pause,       // one node stops for up to 4 s (a stalled process) and goes on
  // Not a fault the system survives: the env server crashes and its journal loses its
  // last record (one that was never flushed). The invariants must catch it; the
  // simulator's own test, that its checks can fail.
  JournalLoss,
};
const char* fault_name(Fault f);
bool parse_fault(const std::string& name, Fault& out);
const std::vector<Fault>& all_faults();

// A run as launch/run starts it, without the DDS.
struct RunSpec {
  Config config;
  EvalMode mode = EvalMode::Crc;
  double p = 0;          // as the mode runs it (mode_p)
  uint64_t eval_seed = 1;
  long episodes = 3;
  int max_steps = 40;
  bool abort_on_missing = false;
  std::vector<std::shared_ptr<const QNetwork>> nets;  // loaded once, shared by every schedule
};

// How long the simulation may go without a step before it counts as stuck: the
// longest a fault may hold a step (a pause, a restart, the step timeouts) and more.
constexpr Time kProgressBound = std::chrono::seconds(20);

}  // namespace gs::simulate
