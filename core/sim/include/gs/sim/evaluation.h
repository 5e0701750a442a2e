#pragma once
// The report's evaluation protocol (§7) in one process: for each mode and each
// p, the same evaluation episodes (seeded apart from training's), each to its
// end or the step cap. Runs are independent and each is sequential (copy counts
// persist across its episodes, as in the seed), so they go in parallel and the
// results do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/config/config.h"
#include "gs/guide/guide.h"
#include "gs/link/coded_link.h"
#include "gs/scout/scout.h"
#include "gs/sim/modes.h"  // the modes and each end of their links (gs_modes)
#include "gs/sim/session.h"

namespace gs {

// A mode's run in one process: its link (the guide's encoder and the scouts'
// receivers refer to it, so it lives as long as the session) and the session.
// Scouts act by their networks (nets, one per scout), at random in mode random, or,
// with no nets, only as a caller chooses (Session::advance(chosen)).
// Their loop escape and random actions draw from policy_seed(seeds.world), never
// from the worlds' seed itself (as the scout processes are given it).
struct ModeSession {
  std::unique_ptr<ModeLink> link;
  std::unique_ptr<Session> session;
};
ModeSession make_mode_session(EvalMode mode, double p, const WorldSpec& world, const LinkSpec& link,
                              const std::vector<std::shared_ptr<const QNetwork>>& nets, ChannelSpec channel,
                              SessionSeeds seeds, bool escape_loops);

struct EvalSpec {
  std::vector<EvalMode> modes;
  std::vector<double> ps;  // the report's: 0, 0.001, 0.01, 0.1, 0.2, 0.3, 0.4
  int episodes = 100;
  int max_steps = 5000;
  uint64_t seed = 1;        // evaluation episodes: episode_seed(Eval, seed, e); policies: policy_seed(seed)
  uint64_t noise_seed = 1;  // NoiseKey::seed
  int threads = 2;
  bool escape_loops = true;  // GreedyPolicy's loop escape
  ChannelSpec channel;       // the model and its shape; each run sets its own p
};

struct EvalRow {
  EvalMode mode{};
  double p = 0;
  int episodes = 0;
  double mean_steps = 0;
  double ci95 = 0;  // half-width of the 95% confidence interval of the mean
  int capped = 0;
  double check_failure_rate = 0;  // failed checks / voted frames
  double bit_error_rate = 0;      // flipped bits / bits sent
  double mean_copies = 0;         // the guide's V, averaged over steps
  int frame_bits = 0;
  double bits_per_step = 0;  // channel bits per step per scout: mean copies times frame bits
  int max_bits_per_step = 0;  // the most any step spent per scout
  double holds_per_episode = 0;  // steps a scout held still waiting for the team's lock
  double losses_per_episode = 0;  // locks lost, all scouts together
  long steps = 0;
  double seconds = 0;
  std::vector<int> episode_steps;
  std::vector<long> episode_returns;        // each episode's team return
  std::vector<uint64_t> episode_digests;    // each episode's play digest (World::play_digest)
};

struct EvalProgress {
  long episodes_done = 0, episodes_total = 0, steps = 0;
  double seconds = 0;
};

// nets: one per scout (unused by norm-free modes like random; may be empty then).
std::vector<EvalRow> evaluate(const WorldSpec& world, const LinkSpec& link,
                              const std::vector<std::shared_ptr<const QNetwork>>& nets, const EvalSpec& spec,
                              const std::function<void(const EvalProgress&)>& progress);

// Mean and 95% CI half-width (Student's t) of a sample.
void mean_ci95(const std::vector<int>& values, double& mean, double& half_width);

}  // namespace gs
