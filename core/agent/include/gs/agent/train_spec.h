#pragma once
// The learner's hyper-parameters, as a config file gives them. Torch-free, so the
// config reader and the tools that only evaluate never pull in LibTorch.
#include <vector>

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

struct TrainSpec {
  DqnParams dqn;
  long episodes = 100000;
  int max_steps = 500;  // a training episode ends here even unsolved
  double epsilon_start = 0.9;
  double epsilon_end = 0.05;
  double epsilon_decay = 16000;  // λ, in episodes
  int threads = 1;               // learners optimising in parallel (see docs/TRAINING.md)
};

}  // namespace gs
