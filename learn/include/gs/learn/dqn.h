#pragma once
// One scout's independent DQN learner (Algorithm 2): experience replay, a soft-
// updated target network, Adam on the MSE TD loss with gradients clipped by value.
// Built on LibTorch (ATen), which stays inside dqn.cpp: this header is torch-free.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/tensor_file.h"
#include "gs/agent/train_spec.h"
#include "gs/base/geometry.h"

namespace gs {

class DqnLearner {
 public:
  // The weights are initialised as torch.nn.Linear does (U(±1/√fan_in)), but
  // from our own generator, so a seed means the same run everywhere.
  DqnLearner(int inputs, int actions, const DqnParams& params, uint64_t seed);
  ~DqnLearner();
  DqnLearner(DqnLearner&&) noexcept;
  DqnLearner& operator=(DqnLearner&&) noexcept;

  // ε-greedy on the online network; obs holds raw coordinates.
  Action act(const Fields& obs, double epsilon);
  void remember(const Fields& obs, Action action, float reward, const Fields& next_obs, bool done);
  // One gradient step on a sampled batch, then the soft target update. Does
  // nothing until the replay holds a batch.
  void optimize();

  // Q-values of the online network for a batch, computed by LibTorch (the same
  // forward the optimiser uses); row-major, obs.size() x actions.
  std::vector<float> q_values(const std::vector<Fields>& obs) const;

  long optimize_steps() const;
  // The online network as deployed (input scale folded into the first layer, so
  // it takes raw coordinates like the seed's).
  QNetwork network() const;

  // Everything needed to continue bit-for-bit: weights, target, Adam moments,
  // replay, generator state. Tensors are stored under `prefix`.
  void save(TensorFile& file, const std::string& prefix) const;
  void load(const TensorFile& file, const std::string& prefix);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
