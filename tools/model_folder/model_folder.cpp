#include "model_folder/model_folder.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "cli/json_file.h"
#include "gs/base/atomic_file.h"

namespace gs::model_folder {

void make_folder(const std::string& dir) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error(dir + ": cannot create folder (" + std::strerror(errno) + ")");
}


void write_curve_files(const std::string& dir, const std::string& csv, const std::string& title,
                       const std::string& x_label, std::vector<plot::Series> series) {
  write_file_atomic(dir + "/curve.csv", csv);
  plot::Figure fig;
  fig.title = title;
  fig.x_label = x_label;
  fig.y_label = "steps per episode";
  fig.log_y = true;
  fig.series = std::move(series);
  plot::write_svg(dir + "/curve.svg", fig);
}

void write_dqn_curve(const std::string& dir, const std::vector<int>& steps, const TrainSpec& spec) {
  std::ostringstream csv;
  csv << "episode,mean_steps_block,mean_steps_last_1000,epsilon\n";
  plot::Series block{"mean of 100 episodes", {}, {}, {}}, running{"mean of the last 1,000", {}, {}, {}};
  const size_t kBlock = 100;
  long window_sum = 0;
  for (size_t end = kBlock; end <= steps.size(); end += kBlock) {
    long sum = 0;
    for (size_t i = end - kBlock; i < end; ++i) sum += steps[i];
    window_sum = 0;
    const size_t from = end >= 1000 ? end - 1000 : 0;
    for (size_t i = from; i < end; ++i) window_sum += steps[i];
    const double mean_block = static_cast<double>(sum) / kBlock;
    const double mean_window = static_cast<double>(window_sum) / static_cast<double>(end - from);
    const double eps = epsilon_for(static_cast<long>(end), spec);
    csv << end << ',' << mean_block << ',' << mean_window << ',' << eps << '\n';
    block.x.push_back(static_cast<double>(end));
    block.y.push_back(mean_block);
    running.x.push_back(static_cast<double>(end));
    running.y.push_back(mean_window);
  }
  write_curve_files(dir, csv.str(), "Training: steps per episode (epsilon-greedy)", "episode", {block, running});
}

TensorFile scout_file(const QNetwork& net, const Config& config, int scout, long episodes) {
  const bool logits = config.train.method == TrainMethod::Imitation;
  TensorFile f = net.to_tensors();
  f.metadata["format"] = "guidescout-qnet-1";
  f.metadata["scenario"] = scenario_name(config.world.scenario);
  f.metadata["grid"] = std::to_string(config.world.grid);
  f.metadata["scouts"] = std::to_string(config.world.scouts);
  f.metadata["items"] = std::to_string(config.world.items);
  f.metadata["scout"] = std::to_string(scout);
  f.metadata["input"] = "observation fields as float32 raw coordinates: guide, scouts, items (row, col)";
  f.metadata["output"] = net.joint().scouts > 0
                             ? "logits of the team's joint actions (scout 1's action the lowest base-5 digit: up, left, "
                               "right, down, stay); this scout acts on its digit of the argmax (imitation of the exact planner)"
                         : logits ? "logits of actions up, left, right, down, stay (imitation of the exact planner)"
                                  : "Q-values of actions up, left, right, down, stay";
  if (logits) f.metadata["method"] = train_method_name(config.train.method);  // a DQN's file stays as it was
  f.metadata["episodes"] = std::to_string(episodes);
  return f;
}

std::string scout_path(const std::string& dir, int scout) { return dir + "/scout" + std::to_string(scout) + ".safetensors"; }

void write_models(const std::string& dir, const Config& config, const std::vector<QNetwork>& nets, long episodes) {
  for (size_t i = 0; i < nets.size(); ++i) {
    const int scout = static_cast<int>(i) + 1;
    write_tensor_file(scout_path(dir, scout), scout_file(nets[i], config, scout, episodes));
  }
}

void write_run_files(const std::string& dir, const Config& config, const RunInfo& run) {
  write_file_atomic(dir + "/config.yaml",
                    "# Trained from " + run.config_path + " by: " + run.command + "\n" + to_yaml(config));
  json::Json info;
  info["config"] = run.config_path;
  info["method"] = train_method_name(config.train.method);
  if (config.train.channel.enabled) {  // absent for the noise-free link, so those files stay as they were
    const TrainChannel& c = config.train.channel;
    info["channel"] = make_channel(c.channel)->describe() + ", handling " + channel_handling_name(c.handling);
  }
  info["seed"] = config.seeds.train;
  info["episodes"] = run.episodes;
  info["seconds_this_run"] = run.seconds;  // gs-sweep reads it back
  info["resumed_from_episode"] = run.first;
  if (!run.dds.empty()) info["dds"] = run.dds;
  json::write_atomic(dir + "/run.json", info);
}

}  // namespace gs::model_folder
