#include "invariants.h"

#include <chrono>

namespace gs::simulate {

namespace {

std::string seconds(Time t) { return std::to_string(seconds_of(t)) + " s"; }

}  // namespace

std::string Invariants::check_record(const EpisodeRecord& r, size_t index, bool before_fault) const {
  const std::string which = "episode " + std::to_string(index);
  if (r.episode != index)
    return "the store's record " + std::to_string(index) + " is episode " + std::to_string(r.episode) +
           " (an episode lost or written twice)";
  if (static_cast<long>(index) >= run_.episodes) return which + ": more episodes than the run's " + std::to_string(run_.episodes);
  if (!run_.abort_on_missing && r.aborted) return which + ": aborted, though a missing action is STAY";
  if (r.aborted && r.missed == 0) return which + ": aborted without a missing action";
  if (!before_fault) return "";
  if (r.missed > 0) return which + ": " + std::to_string(r.missed) + " missed actions with no fault";
  const ReferenceEpisode& want = reference_.at(index);
  if (r.steps != want.steps || r.team_return != want.team_return || r.play_digest != want.digest)
    return which + ": " + std::to_string(r.steps) + " steps, return " + std::to_string(r.team_return) +
           "; gs-eval played " + std::to_string(want.steps) + " steps, return " + std::to_string(want.team_return) +
           (r.play_digest != want.digest ? ", and other moves" : "");
  return "";
}

std::string Invariants::after_event(const std::vector<EpisodeRecord>& stored, Time now, std::optional<Time> first_fault) {
  if (stored.size() < checked_) return "the store lost episodes: " + std::to_string(stored.size()) + " after " + std::to_string(checked_);
  for (; checked_ < stored.size(); ++checked_) {
    const bool before_fault = !first_fault || now < *first_fault;
    if (std::string bad = check_record(stored[checked_], checked_, before_fault); !bad.empty()) return bad;
  }
  if (last_blind_ && !first_fault)
    return last_blind_who_ + " acted on an erasure at " + seconds(*last_blind_) + " with no fault";
  if (last_blind_ && fault_over_ && *last_blind_ > *fault_over_ + kRecoveryBound)
    return last_blind_who_ + " still acted blind at " + seconds(*last_blind_) + ", " +
           seconds(*last_blind_ - *fault_over_) + " after the fault's last effect (" + seconds(*fault_over_) + ")";
  const bool running = static_cast<long>(stored.size()) < run_.episodes;
  if (running && now - last_progress_ > kProgressBound)
    return "no step for " + seconds(now - last_progress_) + " (since " + seconds(last_progress_) + "): stuck";
  return "";
}

std::string Invariants::at_end(const std::vector<EpisodeRecord>& stored, const std::vector<std::string>& unfinished) const {
  if (static_cast<long>(stored.size()) != run_.episodes)
    return "the run stopped with " + std::to_string(stored.size()) + " of " + std::to_string(run_.episodes) +
           " episodes: nothing left to happen (a deadlock)";
  if (!unfinished.empty()) {
    std::string names;
    for (const auto& n : unfinished) names += (names.empty() ? "" : ", ") + n;
    return "the run ended but " + names + " never stopped (SHUTDOWN lost)";
  }
  return "";
}

}  // namespace gs::simulate
