#pragma once
// What a scout that trains in its own process (launch/run --train) learns with: a
// DQN learner (learn/, LibTorch) behind this interface, so that the scout's node and
// its library stay free of LibTorch. The learner sees exactly what the scout does:
// the observations and rewards it decoded from the frames that crossed the link, and
// its own actions.
#include <functional>
#include <memory>

#include "gs/base/geometry.h"

namespace gs::node {

class ScoutLearner {
 public:
  virtual ~ScoutLearner() = default;
  // ε-greedy on the online network.
  virtual Action act(const Fields& observation, double epsilon) = 0;
  // Stores (o, a, r, o', done) and takes one optimisation step: what gs-train's
  // Trainer does for each learner after every step.
  virtual void learn(const Fields& observation, Action action, float reward, const Fields& next, bool done) = 0;
  // Keeps everything needed to go on (weights, target, Adam, replay, generator),
  // with `episodes` (those begun before the next one) as where it stands.
  virtual void checkpoint(long episodes) = 0;
  // The episodes of the checkpoint it was loaded from, or 0 when it started afresh.
  virtual long resumed_at() const = 0;
  // The network as deployed, written where the run's model folder wants it.
  virtual void save_model(long episodes) = 0;
};

// Builds scout `index`'s learner from its seed (learner_seed of the learners' seed
// in START; a checkpoint, where the maker finds one of that seed, replaces it).
using LearnerMaker = std::function<std::unique_ptr<ScoutLearner>(uint64_t seed)>;

}  // namespace gs::node
