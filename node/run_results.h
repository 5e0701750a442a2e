#pragma once
// The env server's results file: the run's settings, its mean steps with a 95% CI,
// and each episode's length, return, missed actions and play digest (launch/run
// --compare checks them all against gs-eval's).
#include <string>

#include "env_server_node.h"
#include "gs/config/config.h"

namespace gs::node {

// The mean episode length and its 95% CI half-width.
void mean_steps(const std::vector<EpisodeRecord>& runs, double& mean, double& ci95);

// seconds: this process's time running; its rate counts only the steps it ran.
std::string results_json(const EnvServerSettings& s, const std::string& vendor, const EnvServerNode& run,
                         double seconds);

// A training run's model folder files besides the networks (the scouts write those),
// as gs-train writes them: config.yaml (with the run's episodes and step cap), run.json, the curve.
void write_training_files(const std::string& dir, Config config, const EnvServerSettings& s, const EnvServerNode& run,
                          double seconds, const std::string& vendor);

}  // namespace gs::node
