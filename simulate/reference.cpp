#include "reference.h"

#include "gs/sim/evaluation.h"

namespace gs::simulate {

std::vector<ReferenceEpisode> reference_episodes(const RunSpec& run) {
  EvalSpec spec;
  spec.modes = {run.mode};
  spec.ps = {run.p};
  spec.episodes = static_cast<int>(run.episodes);
  spec.max_steps = run.max_steps;
  spec.seed = run.eval_seed;
  spec.noise_seed = run.config.seeds.noise;
  spec.threads = 1;
  spec.channel = run.config.channel;
  const EvalRow row = evaluate(run.config.world, run.config.link, run.nets, spec, [](const EvalProgress&) {}).at(0);
  std::vector<ReferenceEpisode> out;
  for (size_t e = 0; e < row.episode_steps.size(); ++e)
    out.push_back({row.episode_steps[e], row.episode_returns[e], row.episode_digests[e]});
  return out;
}

}  // namespace gs::simulate
