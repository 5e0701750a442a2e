#pragma once
// The whole system in one process: the world, the guide, the channel and the
// scouts wired by function calls instead of DDS topics. Training and fast
// evaluation run here; the processes run the same objects over the network.
//
// A step has two halves, so that a caller outside (the Python binding, a learner)
// can act between them: transmit() carries the state's frame over the channel into
// every scout, advance() has every scout act (by its own policy, or as the caller
// chooses) and steps the world. run_episode() is both halves until the episode ends.
#include <cstdint>
#include <memory>
#include <vector>

#include "gs/guide/guide.h"
#include "gs/link/channel.h"
#include "gs/scout/scout.h"
#include "gs/world/world.h"

namespace gs {

struct EpisodeResult {
  uint64_t episode = 0;
  int steps = 0;
  bool capped = false;    // hit the step cap before the goal
  long team_return = 0;   // sum of team rewards
  uint64_t play_digest = 0;  // World::play_digest: the joint actions, in order
  long frames = 0;        // frames voted by all scouts
  long check_failures = 0;
  long bits_flipped = 0;
  long copies_sent = 0;   // the guide's V, summed over the steps (per scout)
  int max_copies = 0;     // the largest V of any step
  long holds = 0;         // scout-steps held still waiting for every scout's lock
  long losses = 0;        // locks lost by any scout
};

struct SessionSeeds {
  uint64_t world = 1;  // episode e's world comes from episode_seed(stream, world, e)
  SeedStream stream = SeedStream::Eval;
  uint64_t noise = 1;  // NoiseKey::seed
};

// What one transmit() did, per scout: the copies that arrived (noisy) and what the
// scout made of them.
struct ScoutStep {
  int copies = 0;          // V of this frame
  int frame_bits = 0;      // bits per copy
  long bits_flipped = 0;   // by the channel, over this scout's copies
  bool check_failed = false;
};

class Session {
 public:
  Session(const WorldSpec& spec, std::unique_ptr<Guide> guide, std::vector<Scout> scouts,
          std::unique_ptr<ChannelModel> channel, SessionSeeds seeds);

  // Starts episode `episode`. Copy counts (V) persist across episodes, as in the
  // seed; recoverer histories do not.
  void begin_episode(uint64_t episode);
  // The link half of a step: the world is observed, the guide sends V copies of
  // (o_t, r_t), the channel corrupts each scout's copies, every scout takes them
  // in, and feedback crosses (a new V from the next frame; a lock from this step's
  // decisions). With `message`, the caller's own bits replace the guide's frame:
  // one copy of them crosses the channel and the scouts' receivers are not run
  // (their actions must then be chosen by the caller).
  void transmit(const BitFrame* message = nullptr);
  // The world half: each scout acts (by its policy, or chosen[i] when chosen is
  // given; a scout waiting for the team's lock holds still either way) and the
  // world steps.
  StepOutcome advance(const Action* chosen = nullptr);
  // Both halves until the episode ends or max_steps.
  EpisodeResult run_episode(uint64_t episode, int max_steps);

  // Between transmit() and advance(): what scout i received and made of it.
  const ScoutStep& scout_step(int i) const { return scout_steps_[static_cast<size_t>(i)]; }
  const BitFrame* received(int i) const { return received_[static_cast<size_t>(i)].data(); }
  const Fields* scout_observation(int i) { return scouts_[static_cast<size_t>(i)].observation(); }
  int scout_reward(int i) const { return scouts_[static_cast<size_t>(i)].reward(); }  // as scout i decoded it
  // The guide's view of the state (what a caller's own message may encode).
  const Fields& state() const { return observation_; }
  int last_reward() const { return reward_; }

  // Totals of the episode so far.
  const EpisodeResult& episode() const { return result_; }
  int scout_count() const { return static_cast<int>(scouts_.size()); }
  void set_channel(std::unique_ptr<ChannelModel> channel) { channel_ = std::move(channel); }
  const World& world() const { return world_; }

 private:
  World world_;
  std::unique_ptr<Guide> guide_;
  std::vector<Scout> scouts_;
  std::unique_ptr<ChannelModel> channel_;
  SessionSeeds seeds_;
  Fields observation_;
  int reward_ = 0;
  bool message_sent_ = false;  // this step carried the caller's bits, not the guide's frame
  EpisodeResult result_;
  std::vector<std::vector<BitFrame>> received_;  // per scout, its copies of this step's frame
  std::vector<std::vector<BitFrame>> erased_;    // which bits of each copy the channel erased
  std::vector<ScoutStep> scout_steps_;
  std::vector<Action> actions_;
};

}  // namespace gs
