#pragma once
// The learner's hyper-parameters, as a config file gives them. Torch-free, so the
// config reader and the tools that only evaluate never pull in LibTorch.
#include <cmath>
#include <cstdint>
#include <vector>

#include "gs/link/channel.h"

namespace gs {

struct DqnParams {
  std::vector<int> hidden = {128, 128};  // widths of the hidden layers (ReLU)
  double lr = 1e-3;                      // Adam step size α
  int batch = 32;                        // B
  double gamma = 0.99;                   // discount γ
  double tau = 0.005;                    // soft target update θ' ← τθ + (1−τ)θ'
  int replay = 50000;                    // replay capacity N
  double grad_clip = 100.0;              // gradients clipped to [−clip, clip]
  double input_scale = 1.0;              // inputs are coordinates × input_scale while training
  double reward_scale = 1.0;             // rewards are multiplied by this while training (the greedy
                                         // policy is the same; smaller Q-values keep the MSE tame)
};

// How the scouts' networks are trained: the report's independent DQN, or imitation
// of the exact planner (DAgger, see docs/TRAINING.md).
enum class TrainMethod : uint8_t { Dqn, Imitation };

inline const char* train_method_name(TrainMethod m) { return m == TrainMethod::Imitation ? "imitation" : "dqn"; }

// Who labels the states. Exact: core/plan's Expert, optimal with a tie-break a network
// fits well, but it judges all 5^M successor joint actions (390,625 for 8 scouts).
// Plan: the first joint action of the constructed collision-free plan (prioritised
// planning along the relaxation's assignment), one plan per state, so big teams can
// be labelled; optimal wherever that plan meets the relaxation's bound.
enum class ImitationExpert : uint8_t { Exact, Plan };

inline const char* imitation_expert_name(ImitationExpert e) { return e == ImitationExpert::Plan ? "plan" : "exact"; }

// DAgger: round 0 rolls out the expert, each later round the current networks (the
// expert's joint action executed instead with probability expert_mix per step);
// every state visited is labelled by the expert and kept, and after each round every
// network is fitted to all of them. The networks' widths and input scale are the
// DQN's keys (hidden, input_scale); a rollout ends at max_steps.
struct ImitationParams {
  int rounds = 6;
  long episodes_per_round = 4000;
  int epochs = 8;            // passes over the labelled states after each round
  int batch = 256;           // minibatch of the softmax cross-entropy fit
  double lr = 1e-3;          // Adam step size
  double expert_mix = 0.2;   // rounds >= 1: probability a step executes the expert's action
  ImitationExpert expert = ImitationExpert::Exact;
  // One joint network for the team (softmax over every joint action), deployed to each
  // scout (QNetwork's JointRole), instead of a network per scout; up to 4 scouts.
  bool joint = false;
  // A joint network fitted to every joint action that starts an optimal plan (the
  // probability of the whole set), not to the expert's one tie-broken label.
  bool optimal_sets = false;
  // With optimal sets: every labelled state also in its seven rotated and mirrored
  // images (the grid's symmetries; the rules are the same in each), so the network
  // learns 8 states for each the expert judges.
  bool symmetries = false;
};

// How a scout's receiver handles what crossed a noisy channel while it trains
// (train.channel.handling): the paper's (adaptive copies V, majority vote, CRC-8 and
// the Message Recoverer: mode crc's link), or none (one copy, no check, no recovery:
// mode noised's link).
enum class ChannelHandling : uint8_t { Crc, None };

inline const char* channel_handling_name(ChannelHandling h) { return h == ChannelHandling::None ? "none" : "crc"; }

// Training through the channel (train.channel, DQN only): absent (enabled false), every
// scout learns over the noise-free link, as the report trains. Present, each scout
// learns from what its own receiver decoded from the noisy copies, the reward as it
// arrived (docs/TRAINING.md). The link's other settings (V's schedule, the recoverer)
// are the config's link: section; the noise's seed comes from seeds.noise.
struct TrainChannel {
  bool enabled = false;
  ChannelSpec channel;  // model and p (and the model's shape keys), as channel: names them
  ChannelHandling handling = ChannelHandling::Crc;
};

struct TrainSpec {
  TrainMethod method = TrainMethod::Dqn;
  TrainChannel channel;
  ImitationParams imitation;
  DqnParams dqn;
  long episodes = 100000;
  int max_steps = 500;  // a training episode ends here even unsolved
  double epsilon_start = 0.9;
  double epsilon_end = 0.05;
  double epsilon_decay = 16000;  // λ, in episodes
  int threads = 1;               // learners optimising in parallel (see docs/TRAINING.md)
};

// ε for an episode: ε_end + (ε_start − ε_end)·exp(−episode/λ), as in the report.
inline double epsilon_for(long episode, double start, double end, double decay) {
  return end + (start - end) * std::exp(-static_cast<double>(episode) / decay);
}
inline double epsilon_for(long episode, const TrainSpec& spec) {
  return epsilon_for(episode, spec.epsilon_start, spec.epsilon_end, spec.epsilon_decay);
}

}  // namespace gs
