#pragma once
// Training by imitation of the exact planner (DAgger): round 0 rolls out the
// expert, each later round the current networks (the expert's joint action
// executed instead with probability expert_mix per step); every state visited is
// labelled by the expert (gs/plan/expert.h) and kept; after each round every
// scout's network is fitted to all of them. The rollouts draw their worlds from the
// training seed stream and observe what a training scout receives (NoiseFreeLink),
// as the DQN trainer does. Deterministic by seed.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/train_spec.h"
#include "gs/base/spec.h"

namespace gs {

struct ImitationRound {
  int round = 0;
  long states = 0;                // labelled so far, all rounds
  std::vector<double> accuracy;   // per scout, on every labelled state, after this round's fit
  double greedy_mean_steps = 0;   // the fitted networks acting alone (kCurveEpisodes episodes)
  double seconds = 0;             // since the run began
};

struct ImitationProgress {
  int round = 0;                  // the round under way (0-based)
  const char* phase = "";         // "rollout" or "fit"
  long episodes = 0;              // of this round's rollout, done
  long states = 0;                // labelled so far
  double labels_per_second = 0;   // this round's rollout
  double seconds = 0;             // since the run began
  const ImitationRound* last = nullptr;  // the last finished round, if any
};

class ImitationTrainer {
 public:
  // Episodes of the greedy curve after each round, drawn after every rollout's.
  static constexpr long kCurveEpisodes = 500;

  ImitationTrainer(const WorldSpec& world, const TrainSpec& spec, uint64_t seed);
  ~ImitationTrainer();

  // Runs every round, or until `stop` is set (checked between episodes and fits).
  // Calls progress about every `progress_seconds`, and after each round.
  void run(const std::atomic<bool>& stop, const std::function<void(const ImitationProgress&)>& progress,
           double progress_seconds = 2.0);

  const std::vector<ImitationRound>& rounds() const;
  long episodes_done() const;                 // rollout episodes
  std::vector<QNetwork> networks() const;     // one per scout, as deployed (logits out)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
