#include "run_results.h"

#include "cli/json_file.h"
#include "model_folder/model_folder.h"

namespace gs::node {

void mean_steps(const std::vector<EpisodeRecord>& runs, double& mean, double& ci95) {
  std::vector<int> steps;
  for (const auto& r : runs) steps.push_back(r.steps);
  mean_ci95(steps, mean, ci95);
}

std::string results_json(const EnvServerSettings& s, const std::string& vendor, const EnvServerNode& run,
                         double seconds) {
  gs::json::Json steps = gs::json::Json::array();
  long total = 0;
  int capped = 0, missed = 0, aborted = 0;
  gs::json::Json returns = gs::json::Json::array(), misses = gs::json::Json::array(),
                 digests = gs::json::Json::array();
  for (const auto& r : run.runs()) {
    steps.push_back(r.steps);
    total += r.steps;
    capped += r.capped;
    missed += r.missed;
    aborted += r.aborted;
    returns.push_back(r.team_return);
    misses.push_back(r.missed);
    digests.push_back(digest_hex(r.play_digest));
  }
  double mean = 0, ci = 0;
  mean_steps(run.runs(), mean, ci);
  gs::json::Json j;
  j["scenario"] = scenario_name(s.world.scenario);
  j["mode"] = mode_name(s.mode);
  j["p"] = s.p;
  j["dds"] = vendor;
  j["seed"] = s.seed;
  j["episodes"] = run.runs().size();
  j["mean_steps"] = mean;
  j["ci95"] = ci;
  j["capped"] = capped;
  j["aborted"] = aborted;
  j["missed_actions"] = missed;
  j["steps"] = total;
  j["seconds"] = seconds;
  j["steps_per_second"] = seconds > 0 ? static_cast<double>(run.steps_this_run()) / seconds : 0.0;
  j["episode_steps"] = steps;
  j["episode_returns"] = returns;
  j["episode_missed"] = misses;
  j["episode_digests"] = digests;
  return gs::json::layout(j);
}

void write_training_files(const std::string& dir, Config config, const EnvServerSettings& s, const EnvServerNode& run,
                          double seconds, const std::string& vendor) {
  config.train.episodes = s.episodes;
  config.train.max_steps = s.max_steps;
  std::vector<int> steps;
  for (const auto& r : run.runs()) steps.push_back(r.steps);
  model_folder::write_dqn_curve(dir, steps, config.train);
  model_folder::write_run_files(dir, config, {config.source, "launch/run --train (gs-env-server over DDS)", s.episodes,
                                              seconds, run.resumed_from(), vendor});
}

}  // namespace gs::node
