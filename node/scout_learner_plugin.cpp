// The learner plugin (libgs_scout_learner.so): what gs-scout --train loads at run
// time, so that a scout that only acts never loads LibTorch (its ~280 shared
// libraries cost every scout ~0.8 s at start, and every restart as much).
#include "dqn_scout_learner.h"

extern "C" __attribute__((visibility("default"))) void gs_scout_learner_maker(const gs::Config& config, int id,
                                                                             const gs::node::DqnScoutFiles& files,
                                                                             gs::node::LearnerMaker& out) {
  out = gs::node::dqn_scout_learner(config, id, files);
}
