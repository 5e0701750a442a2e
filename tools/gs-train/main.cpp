// gs-train: trains the scouts' networks over the noise-free link, as the config's
// train.method says (dqn: the report's §6.2.1; imitation: DAgger on the exact
// planner), or, with train.channel, DQN through a noisy channel (each scout learns
// from what its receiver decoded), and writes the model folder: scout<i>.safetensors,
// config.yaml (the effective config, every key written out), run.json, curve.csv and
// curve.svg. DQN: Ctrl-C leaves checkpoint.safetensors, from which --resume continues
// bit-for-bit. Imitation: Ctrl-C stops and writes nothing; through the channel:
// Ctrl-C writes the curve only. Neither has --resume.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <sstream>

#include "cli/cli.h"
#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/config/config.h"
#include "gs/learn/imitation_trainer.h"
#include "gs/learn/trainer.h"
#include "model_folder/model_folder.h"

namespace {

using namespace gs;

constexpr const char* kUsage =
    "usage: gs-train --config FILE --out DIR [options]\n"
    "  Trains one network per scout as the config's train: section says (method dqn or\n"
    "  imitation), over the noise-free link, or (dqn with train.channel) through the noisy\n"
    "  channel, each scout learning from what its receiver decoded; progress every 2 s; writes\n"
    "  DIR as a model folder (scout<i>.safetensors, config.yaml, run.json, curve.csv, curve.svg).\n"
    "  dqn: Ctrl-C writes DIR/checkpoint.safetensors and --resume continues from it, bit for bit;\n"
    "  imitation: Ctrl-C stops without writing; dqn through the channel: Ctrl-C writes only the\n"
    "  curve; both refuse --resume (and imitation --episodes).\n"
    "  Exit status: 0 when trained, 130 when interrupted (checkpoint written), 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --config FILE   the config to train (required)\n"
    "  --out DIR       the model folder to write (required)\n"
    "  --episodes N    training episodes (default the config's train.episodes)\n"
    "  --threads N     LibTorch threads (default the config's train.threads)\n"
    "  --resume        continue DIR/checkpoint.safetensors\n"
    "  --help, --version\n";

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

// The command as typed, on one line, for the written config's first comment.
std::string command_line(int argc, char** argv) {
  std::string line = "gs-train";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s % 3600 / 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

// curve.csv: one row per round (states labelled, each scout's accuracy or the joint
// network's, the greedy policy's mean steps); curve.svg: the mean steps per round.
void write_imitation_curve(const std::string& dir, const std::vector<ImitationRound>& rounds, bool joint) {
  std::ostringstream csv;
  csv << "round,states,greedy_mean_steps";
  if (joint) csv << ",accuracy_joint";
  for (size_t i = 0; !joint && !rounds.empty() && i < rounds[0].accuracy.size(); ++i) csv << ",accuracy_scout" << i + 1;
  csv << "\n";
  plot::Series greedy{"greedy policy, " + std::to_string(ImitationTrainer::kCurveEpisodes) + " episodes", {}, {}, {}};
  for (const ImitationRound& r : rounds) {
    csv << r.round << ',' << r.states << ',' << r.greedy_mean_steps;
    for (double a : r.accuracy) csv << ',' << a;
    csv << '\n';
    greedy.x.push_back(r.round);
    greedy.y.push_back(r.greedy_mean_steps);
  }
  model_folder::write_curve_files(dir, csv.str(), "Imitation (DAgger): steps per episode after each round", "round", {greedy});
}

void print_imitation_progress(const ImitationProgress& p, const ImitationParams& params) {
  double accuracy = 0;
  if (p.last)
    for (double a : p.last->accuracy) accuracy += a / static_cast<double>(p.last->accuracy.size());
  // The rounds grow (DAgger keeps every state), so the ETA assumes each remaining
  // round costs what the last one did.
  const double per_round = p.last ? p.last->seconds / (p.last->round + 1) : 0;
  const double eta = per_round * (params.rounds - (p.last ? p.last->round + 1 : 0));
  std::printf("round %d/%d %s  episode %ld/%ld  states %ld  accuracy %.4f  greedy steps %.3f  %.0f labels/s  ETA %s\n",
              p.round + 1, params.rounds, p.phase, p.episodes, params.episodes_per_round, p.states, accuracy,
              p.last ? p.last->greedy_mean_steps : 0.0, p.labels_per_second, p.last ? duration(eta).c_str() : "?");
  std::fflush(stdout);
}

int train_imitation(const cli::Args& args, const Config& config, const std::string& config_path, const std::string& dir,
                    const std::string& command) {
  if (args.flag("resume"))
    throw cli::UsageError("--resume: an imitation run cannot be resumed (rerun it: it is deterministic by seed)");
  if (args.value("episodes"))
    throw cli::UsageError("--episodes: imitation's episodes are train.imitation.rounds x episodes_per_round");
  const ImitationParams& p = config.train.imitation;
  std::printf("gs-train: imitation of the exact planner%s, %s %dx%d, %d scouts, %d items; %d rounds x %ld episodes, "
              "seed %llu -> %s\n",
              p.joint ? " (one joint network)" : "", scenario_name(config.world.scenario), config.world.grid,
              config.world.grid, config.world.scouts,
              config.world.items, p.rounds, p.episodes_per_round, static_cast<unsigned long long>(config.seeds.train),
              dir.c_str());
  std::fflush(stdout);
  ImitationTrainer trainer(config.world, config.train, config.seeds.train);
  const auto start = std::chrono::steady_clock::now();
  trainer.run(g_stop, [&](const ImitationProgress& progress) { print_imitation_progress(progress, p); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (g_stop.load()) {
    std::printf("gs-train: interrupted in round %zu; nothing written (imitation runs are not resumable)\n",
                trainer.rounds().size() + 1);
    return 130;
  }
  write_imitation_curve(dir, trainer.rounds(), p.joint);
  model_folder::write_models(dir, config, trainer.networks(), trainer.episodes_done());
  model_folder::write_run_files(dir, config, {config_path, command, trainer.episodes_done(), seconds, 0, ""});
  std::printf("gs-train: done, %d rounds in %s; model in %s\n", p.rounds, duration(seconds).c_str(), dir.c_str());
  return 0;
}

int train_dqn(const cli::Args& args, const Config& config, const std::string& config_path, const std::string& dir,
              const std::string& command) {
  const std::string checkpoint = dir + "/checkpoint.safetensors";
  const TrainChannel& channel = config.train.channel;
  if (channel.enabled && args.flag("resume"))
    throw cli::UsageError("--resume: a run through the channel cannot be resumed (its copy counts carry across "
                          "episodes; rerun it: it is deterministic by seed)");
  Trainer trainer(config.world, config.train, config.seeds, config.link);
  if (args.flag("resume")) {
    trainer.load_checkpoint(checkpoint);
    std::printf("gs-train: resumed from %s at episode %ld\n", checkpoint.c_str(), trainer.episodes_done());
  }
  std::printf("gs-train: %s %dx%d, %d scouts, %d items; %ld episodes, seed %llu, %d thread(s) -> %s\n",
              scenario_name(config.world.scenario), config.world.grid, config.world.grid, config.world.scouts,
              config.world.items, config.train.episodes, static_cast<unsigned long long>(config.seeds.train),
              config.train.threads, dir.c_str());
  if (channel.enabled)
    std::printf("gs-train: through the channel: %s, p %g, handling %s (mode %s's link), noise seed %llu\n",
                channel.channel.model.c_str(), channel.channel.p, channel_handling_name(channel.handling),
                mode_name(channel_handling_mode(channel.handling)),
                static_cast<unsigned long long>(config.seeds.noise));
  std::fflush(stdout);
  const long first = trainer.episodes_done();
  const auto start = std::chrono::steady_clock::now();
  trainer.run(g_stop, [&](const TrainProgress& p) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(p.episode - first) / std::max(seconds, 1e-9);
    const double eta = rate > 0 ? static_cast<double>(config.train.episodes - p.episode) / rate : 0;
    std::printf("episode %ld/%ld (%.1f%%)  mean steps (last 1000) %.2f  eps %.3f  %.0f steps/s  ETA %s\n", p.episode,
                config.train.episodes, 100.0 * static_cast<double>(p.episode) / static_cast<double>(config.train.episodes),
                p.mean_steps, p.epsilon, p.steps_per_second, duration(eta).c_str());
    std::fflush(stdout);
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  model_folder::write_dqn_curve(dir, trainer.episode_steps(), config.train);
  if (g_stop.load() && channel.enabled) {
    std::printf("gs-train: interrupted at episode %ld; curve written, no model and no checkpoint (a run through the channel is not resumable)\n",
                trainer.episodes_done());
    return 130;
  }
  if (g_stop.load()) {
    trainer.save_checkpoint(checkpoint);
    std::printf("gs-train: interrupted at episode %ld; checkpoint %s (continue with --resume)\n",
                trainer.episodes_done(), checkpoint.c_str());
    return 130;
  }
  model_folder::write_models(dir, config, trainer.networks(), trainer.episodes_done());
  model_folder::write_run_files(dir, config, {config_path, command, trainer.episodes_done(), seconds, first, ""});
  std::remove(checkpoint.c_str());
  std::printf("gs-train: done, %ld episodes in %s; model in %s\n", trainer.episodes_done(), duration(seconds).c_str(),
              dir.c_str());
  return 0;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"config", "out", "episodes", "threads"}, {"resume"});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  const std::string config_path = args.required("config");
  const std::string dir = args.required("out");
  Config config = load_config(config_path);
  config.train.episodes = args.integer("episodes", config.train.episodes, 1, 1000000000L);
  config.train.threads = static_cast<int>(args.integer("threads", config.train.threads, 1, 64));
  model_folder::make_folder(dir);

  // Signals go to a flag checked between episodes; a DQN run then checkpoints.
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const std::string command = command_line(argc, argv);
  if (config.train.method == TrainMethod::Imitation) return train_imitation(args, config, config_path, dir, command);
  return train_dqn(args, config, config_path, dir, command);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard({"gs-train", kUsage}, argc, argv, run);
}
