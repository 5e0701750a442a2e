#pragma once
// A model folder, as gs-train writes it and gs-eval and launch/run read it:
// scout<i>.safetensors (one network per scout), config.yaml (the effective config),
// run.json, curve.csv and curve.svg. gs-train writes it in one process; a training
// run over DDS writes the same files from its processes (each scout its network, the
// env server the rest), so the two folders compare file by file.
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/tensor_file.h"
#include "gs/config/config.h"
#include "plot/svg_plot.h"

namespace gs::model_folder {

// Creates dir (not its parents); an existing one is fine.
void make_folder(const std::string& dir);

// Scout `scout`'s (1-based) network as its file holds it: the tensors and the metadata.
TensorFile scout_file(const QNetwork& net, const Config& config, int scout, long episodes);
std::string scout_path(const std::string& dir, int scout);  // DIR/scout<i>.safetensors
void write_models(const std::string& dir, const Config& config, const std::vector<QNetwork>& nets, long episodes);

// DIR/curve.csv as given and DIR/curve.svg of its series (steps per episode, log scale).
void write_curve_files(const std::string& dir, const std::string& csv, const std::string& title,
                       const std::string& x_label, std::vector<plot::Series> series);
// A DQN run's curve: one row per block of 100 episodes, with the mean of the last 1,000 and ε.
void write_dqn_curve(const std::string& dir, const std::vector<int>& steps, const TrainSpec& spec);

struct RunInfo {
  std::string config_path;  // the config the run read
  std::string command;      // the command line, for config.yaml's first comment
  long episodes = 0;
  double seconds = 0;       // this run's
  long first = 0;           // the episode it resumed at (0: from the start)
  std::string dds;          // a run over DDS: its vendor layout (absent in gs-train's run.json)
};
// config.yaml (the effective config, every key written out) and run.json.
void write_run_files(const std::string& dir, const Config& config, const RunInfo& run);

}  // namespace gs::model_folder
