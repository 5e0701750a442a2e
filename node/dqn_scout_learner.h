#pragma once
// The learner a gs-scout process trains with (launch/run --train): learn/'s DQN,
// the one gs-train's Trainer runs for each scout, with its checkpoint and its model
// file. LibTorch stays in the .cpp files of learn/ and of this library.
#include <string>

#include "gs/config/config.h"
#include "scout_learner.h"

namespace gs::node {

struct DqnScoutFiles {
  std::string checkpoint;  // written every so many episodes and when the scout stops
  std::string model;       // the network as deployed, when the scout stops
  bool resume = false;     // start from the checkpoint where it exists (a restarted scout)
};

// Scout `id`'s (1-based) learner maker for `config`'s world and train: section.
// Resuming refuses a checkpoint made with another seed (another run), naming the file.
LearnerMaker dqn_scout_learner(const Config& config, int id, DqnScoutFiles files);

}  // namespace gs::node
