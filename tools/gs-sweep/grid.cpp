// The sweep's grid: the report's values of (α, B, λ, τ), or --quick's, and a run per point.
#include <cmath>
#include <cstdio>

#include "sweep.h"

namespace gs::sweep {

Grid report_grid(Scenario scenario) {
  const std::vector<double> taus = {5e-4, 1e-3, 5e-3, 1e-2, 5e-2};
  if (scenario == Scenario::Spread) return {{1e-4, 1e-3}, {64, 128, 256}, {14000, 16000, 18000, 20000}, taus, 150000};
  return {{1e-4, 1e-3}, {32, 64, 128, 256}, {8000, 10000, 12000, 14000, 16000, 20000}, taus, 100000};
}

Grid quick_grid(const Config& base, long episodes) {
  return {{1e-4, 1e-3}, {base.train.dqn.batch}, {static_cast<double>(episodes) / 5}, {5e-3, 1e-2}, episodes};
}

std::string num(double v) {  // 0.0001, 16000: as the report writes them; JSON has no NaN
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::vector<Run> make_runs(const Config& base, const Grid& grid, const std::string& out) {
  const std::string prefix = base.world.scenario == Scenario::Spread ? "Spread" : "FindingTreat";
  std::vector<Run> runs;
  for (double lr : grid.lr)
    for (int batch : grid.batch)
      for (double decay : grid.decay)
        for (double tau : grid.tau) {
          Run run;
          run.name = prefix + "_" + num(lr) + "_" + std::to_string(batch) + "_" + num(decay) + "_" + num(tau);
          run.dir = out + "/" + run.name;
          run.config = base;
          TrainSpec& train = run.config.train;
          train.dqn.lr = lr;
          train.dqn.batch = batch;
          train.epsilon_decay = decay;
          train.dqn.tau = tau;
          train.episodes = grid.episodes;
          parse_config(to_yaml(run.config), run.name);  // a bad point (replay < B) stops here, before any training
          runs.push_back(std::move(run));
        }
  return runs;
}

}  // namespace gs::sweep
