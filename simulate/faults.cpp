// The schedule's fault, drawn from its seed: which node, when, for how long.
#include "simulation_parts.h"

namespace gs::simulate {

namespace {

// The faults a run must survive, which --faults cycles through by default.
const std::vector<Fault> kFaults = {Fault::None, Fault::Spikes, Fault::Duplicates, Fault::Crash, Fault::Pause};
const char* const kNames[] = {"none", "spikes", "duplicates", "crash", "pause", "journal-loss"};

}  // namespace

const char* fault_name(Fault f) { return kNames[static_cast<size_t>(f)]; }

bool parse_fault(const std::string& name, Fault& out) {
  for (Fault f : kFaults)
    if (name == fault_name(f)) {
      out = f;
      return true;
    }
  if (name != fault_name(Fault::JournalLoss)) return false;
  out = Fault::JournalLoss;
  return true;
}

const std::vector<Fault>& all_faults() { return kFaults; }

// About how many events and how much time the run takes without faults, so that a
// crash or a pause lands inside it.
void Simulation::plan_fault() {
  long steps = 0;
  for (const auto& e : reference_) steps += e.steps;
  const long events = 40 + steps * (6 + 3 * run_.config.world.scouts);
  victim_ = static_cast<int>(rng_.uniform(static_cast<uint32_t>(members_.size())));
  if (fault_ == Fault::JournalLoss) victim_ = 0;  // the env server, once it has finished an episode
  if (fault_ == Fault::Crash || fault_ == Fault::JournalLoss) {
    crash_at_event_ = 1 + static_cast<long>(rng_.uniform(static_cast<uint32_t>(events)));
    restart_after_ = Time(static_cast<int64_t>(50 + rng_.uniform(2450)) * 1000000);
    fault_note_ = "crash " + name(victim_) + ": the run ended before event " + std::to_string(crash_at_event_);
  } else if (fault_ == Fault::Pause) {
    const auto span = static_cast<uint32_t>(30 + steps);  // milliseconds
    pause_from_ = Time(static_cast<int64_t>(rng_.uniform(span)) * 1000000);
    pause_until_ = pause_from_ + Time(static_cast<int64_t>(100 + rng_.uniform(3900)) * 1000000);
    first_fault_ = pause_from_;
    invariants_.fault_lasts(pause_until_);
    fault_note_ = "pause " + name(victim_) + " from " + std::to_string(seconds_of(pause_from_)) +
                  " s to " + std::to_string(seconds_of(pause_until_)) + " s";
  }
}

}  // namespace gs::simulate
