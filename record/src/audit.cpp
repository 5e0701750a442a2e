#include "gs/record/audit.h"

namespace gs::record {

void RunAudit::state(const wire::WorldState& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++episodes_[s.episode].states;
  any_states_ = true;
}

void RunAudit::action(const wire::ScoutAction& a) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++episodes_[a.episode].actions;
  any_actions_ = true;
}

void RunAudit::control(const wire::EpisodeControl& c) {
  if (!wire::ends_episode(c)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Episode& e = episodes_[c.episode];
  e.ended = true;
  e.steps = c.steps;
  e.missed = c.missed_actions;
}

std::string RunAudit::gaps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string first;
  int short_episodes = 0;
  for (const auto& [id, e] : episodes_) {
    // A late action (after its step timed out) is published, and recorded, all the same.
    const uint32_t actions = static_cast<uint32_t>(scouts_) * e.steps - e.missed;
    // A stream that never came is not this recording's (a replay of frames records no states).
    if (!e.ended || ((!any_states_ || e.states == e.steps) && (!any_actions_ || e.actions >= actions))) continue;
    if (short_episodes++ == 0)
      first = "episode " + std::to_string(id) + ": " + std::to_string(e.states) + " of " + std::to_string(e.steps) +
              " states, " + std::to_string(e.actions) + " of " + std::to_string(actions) + " actions";
  }
  if (short_episodes > 1) first += " (" + std::to_string(short_episodes - 1) + " more episodes short)";
  return first;
}

void RunAudit::sample(const wire::Sample& sample) {
  if (const auto* s = std::get_if<wire::WorldState>(&sample)) state(*s);
  if (const auto* a = std::get_if<wire::ScoutAction>(&sample)) action(*a);
  if (const auto* c = std::get_if<wire::EpisodeControl>(&sample)) control(*c);
}

std::string RunAudit::verdict() const {
  const std::string missing = gaps();
  if (!missing.empty()) return "warning: the recording misses samples: " + missing;
  return "every state and action of the " + std::to_string(episodes_ended()) + " episodes that ended";
}

int RunAudit::episodes_ended() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const auto& [id, e] : episodes_) n += e.ended;
  return n;
}

}  // namespace gs::record
