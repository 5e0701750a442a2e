#include "batch_policy.h"

#include <stdexcept>
#include <string>

namespace gs::binding {

BatchPolicy::BatchPolicy(std::vector<std::shared_ptr<const QNetwork>> nets, const EscapeRule& escape, int envs)
    : nets_(std::move(nets)), envs_(envs), episode_(static_cast<size_t>(envs), -1) {
  if (nets_.empty()) throw std::invalid_argument("model: no networks");
  if (envs < 1) throw std::invalid_argument("num_envs: " + std::to_string(envs) + " (must be at least 1)");
  policies_.reserve(static_cast<size_t>(envs) * nets_.size());
  for (int e = 0; e < envs; ++e)
    for (size_t i = 0; i < nets_.size(); ++i) policies_.emplace_back(nets_[i], escape, static_cast<int>(i));
  observation_.resize(static_cast<size_t>(fields()));
}

void BatchPolicy::act(const uint8_t* observations, const int64_t* episodes, const uint8_t* held, uint8_t* actions) {
  const size_t m = nets_.size(), f = observation_.size();
  for (size_t e = 0; e < static_cast<size_t>(envs_); ++e) {
    if (episode_[e] != episodes[e]) {
      episode_[e] = episodes[e];
      for (size_t i = 0; i < m; ++i) policies_[e * m + i].begin_episode(static_cast<uint64_t>(episodes[e]));
    }
    for (size_t i = 0; i < m; ++i) {
      const size_t k = e * m + i;
      if (held[k]) {
        actions[k] = static_cast<uint8_t>(action_index(Action::Stay));
        continue;
      }
      observation_.assign(observations + k * f, observations + (k + 1) * f);
      actions[k] = static_cast<uint8_t>(action_index(policies_[k].act(observation_)));
    }
  }
}

}  // namespace gs::binding
