#pragma once
// The whole system in one process: the world, the guide, the channel and the
// scouts wired by function calls instead of DDS topics. Training and fast
// evaluation run here; the processes run the same objects over the network.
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

class Session {
 public:
  Session(const WorldSpec& spec, std::unique_ptr<Guide> guide, std::vector<Scout> scouts,
          std::unique_ptr<ChannelModel> channel, SessionSeeds seeds);

  // Runs episode `episode` to its end or to max_steps. Copy counts (V) persist
  // across episodes, as in the seed; recoverer histories do not.
  EpisodeResult run_episode(uint64_t episode, int max_steps);

  void set_channel(std::unique_ptr<ChannelModel> channel) { channel_ = std::move(channel); }
  const World& world() const { return world_; }

 private:
  World world_;
  std::unique_ptr<Guide> guide_;
  std::vector<Scout> scouts_;
  std::unique_ptr<ChannelModel> channel_;
  SessionSeeds seeds_;
  Fields observation_;
  std::vector<BitFrame> copies_;
  std::vector<BitFrame> erased_;  // which bits of each copy the channel erased (erasure channels)
  std::vector<Action> actions_;
};

}  // namespace gs
