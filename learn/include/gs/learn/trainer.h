#pragma once
// Training as the report does it (§6.2.1): every scout an independent DQN
// learner, all acting in one world over the noise-free link, ε decaying per
// episode. Deterministic by seed, whatever the thread count.
//
// With spec.channel.enabled, the episode runs through the in-process pipeline
// gs-eval uses (make_mode_session: world -> guide -> channel -> receivers ->
// scouts, the scouts with no networks so the learners choose): each learner acts
// on, and remembers, what its own scout's receiver decoded from the noisy copies,
// the reward as it arrived. docs/TRAINING.md says exactly what a scout learns from.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/train_spec.h"
#include "gs/base/rng.h"
#include "gs/base/spec.h"
#include "gs/config/config.h"
#include "gs/learn/dqn.h"
#include "gs/link/codec.h"
#include "gs/sim/modes.h"
#include "gs/world/world.h"

namespace gs {

struct TrainProgress {
  long episode = 0;           // episodes finished
  double mean_steps = 0;      // over the last 1,000 episodes
  double epsilon = 0;
  double steps_per_second = 0;
  long env_steps = 0;
};

// What a learner stored, for tests and inspection (training through the channel
// only): scout i's (o_t, r_t) and (o_{t+1}, r_{t+1}) as it decoded them, its action,
// the step's outcome, and the guide's view of the state after it (the truth o_{t+1}
// was sent from).
using TransitionObserver = std::function<void(int scout, const Fields& state_after, const Message& now, Action action,
                                              const Message& next, const StepOutcome& outcome)>;

class Trainer {
 public:
  // The worlds come from seeds.train's training stream, learner i's seed is
  // dqn_learner_seed(seeds, i). link and seeds.noise matter only with
  // spec.channel.enabled: the link's settings (V's schedule, the recoverer: the
  // config's link:) and the channel's noise, whose key seed is train_noise_seed(noise).
  Trainer(const WorldSpec& world, const TrainSpec& spec, const SeedSpec& seeds, const LinkSpec& link = LinkSpec{});
  ~Trainer();

  // Trains until spec.episodes are done or `stop` is set (checked between
  // episodes). Calls progress about every `progress_seconds`.
  void run(const std::atomic<bool>& stop, const std::function<void(const TrainProgress&)>& progress,
           double progress_seconds = 2.0);

  // Called for every stored transition of a run through the channel (none else).
  void observe_transitions(TransitionObserver observer);

  long episodes_done() const;
  const std::vector<int>& episode_steps() const;  // per finished episode
  std::vector<QNetwork> networks() const;          // one per scout, as deployed

  // A checkpoint is one safetensors file; loading it continues bit-for-bit. Not for
  // a run through the channel (its copy counts V carry across episodes and are not
  // in it): both throw std::logic_error there.
  void save_checkpoint(const std::string& path) const;
  void load_checkpoint(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
