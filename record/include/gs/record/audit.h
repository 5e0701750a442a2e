#pragma once
// Whether a recording holds every state and action of each episode it saw end. A
// volatile topic keeps nothing for a reader matched late, so a recorder that joins
// a run after it started misses its first samples; the env server's END says how
// many steps ran and how many actions never came, which is enough to tell. A stream
// with no sample at all (states, when only scouts run under gs-replay) is not judged.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "gs/transport/wire.h"
#include "gs/transport/wire_types.h"

namespace gs::record {

class RunAudit {
 public:
  explicit RunAudit(int scouts) : scouts_(scouts) {}
  void state(const wire::WorldState& s);
  void action(const wire::ScoutAction& a);
  void control(const wire::EpisodeControl& c);
  void sample(const wire::Sample& s);  // any of the three above; other types count for nothing
  // "" when every ended episode is whole, else the first gaps:
  // "episode 0: 3 of 4 states, 6 of 8 actions (2 more episodes short)".
  std::string gaps() const;
  int episodes_ended() const;
  // What a recorder says at the end: "every state and action of the 3 episodes that
  // ended", else "warning: the recording misses samples: " and the gaps.
  std::string verdict() const;

 private:
  struct Episode {
    uint32_t states = 0, actions = 0;
    bool ended = false;
    uint32_t steps = 0, missed = 0;
  };
  int scouts_;
  mutable std::mutex mutex_;
  std::map<uint32_t, Episode> episodes_;
  bool any_states_ = false, any_actions_ = false;
};

}  // namespace gs::record
