#pragma once
// What must hold after every event of a simulated run, whatever the schedule:
// - no finished episode lost or written twice (the store holds episodes 0, 1, 2, ...);
// - an episode that ended before any fault is gs-eval's (length, return, play), and
//   missed no action;
// - progress: a step within kProgressBound of the last (no deadlock, no livelock);
// - recovery: no scout acts blind (on an erasure, its frame never having come) with
//   no fault, nor longer than kRecoveryBound after the fault's last effect;
// - the missing-action policy as docs/RELIABILITY.md says: with stay no episode is
//   aborted; with abort an aborted episode missed an action;
// - at the end: every episode ran and every live node heard SHUTDOWN.
#include <optional>
#include <string>
#include <vector>

#include "episode_store.h"
#include "reference.h"

namespace gs::simulate {

class Invariants {
 public:
  Invariants(const RunSpec& run, const std::vector<ReferenceEpisode>& reference)
      : run_(run), reference_(reference) {}

  // A step was taken (a WorldState, or an episode's end), at `now`.
  void progressed(Time now) { last_progress_ = now; }
  // A scout acted on a step whose frame it never got.
  void acted_blind(Time now, const std::string& who) {
    if (!last_blind_) first_blind_who_ = who;
    last_blind_ = now;
    last_blind_who_ = who;
  }
  // The fault's effects last until at least `t` (a restart's end, a pause's, a late message's arrival).
  void fault_lasts(Time t) { fault_over_ = fault_over_ ? std::max(*fault_over_, t) : t; }
  // After every event: "" or what broke.
  std::string after_event(const std::vector<EpisodeRecord>& stored, Time now, std::optional<Time> first_fault);
  // When the queue is empty: "" or what is wrong with how the run ended.
  std::string at_end(const std::vector<EpisodeRecord>& stored, const std::vector<std::string>& unfinished) const;

 private:
  std::string check_record(const EpisodeRecord& r, size_t index, bool before_fault) const;

  const RunSpec& run_;
  const std::vector<ReferenceEpisode>& reference_;
  size_t checked_ = 0;  // records already checked (they never change)
  Time last_progress_{};
  std::optional<Time> last_blind_, fault_over_;
  std::string first_blind_who_, last_blind_who_;
};

// How long after a fault's last effect the run must be back in lockstep.
constexpr Time kRecoveryBound = std::chrono::seconds(4);

}  // namespace gs::simulate
