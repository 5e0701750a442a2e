#pragma once
// Loads the learner plugin (node/scout_learner_plugin.cpp) beside the program, or in
// LIBDIR/guidescout when installed, and makes scout `id`'s learner maker with it.
// Throws std::runtime_error naming the paths tried and why each failed.
#include "dqn_scout_learner.h"

namespace gs::node {

LearnerMaker load_dqn_scout_learner(const Config& config, int id, const DqnScoutFiles& files);

}  // namespace gs::node
