// Learning speed: one DQN optimise step (Algorithm 2's inner loop) at the
// report's batch sizes and networks, and whole training steps; each beside the
// seed's figure (shared/reference/seed-facts.md).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <vector>

#include "gs/base/rng.h"
#include "gs/config/config.h"
#include "gs/learn/dqn.h"
#include "gs/learn/trainer.h"
#include "harness.h"

namespace {

using namespace gs;

double optimize_rate(const std::vector<int>& hidden, int batch) {
  DqnParams p;
  p.hidden = hidden;
  p.batch = batch;
  p.input_scale = 0.25;
  DqnLearner learner(10, kActionCount, p, 1);
  Rng rng(2);
  Fields a(10), b(10);
  for (int i = 0; i < 5000; ++i) {
    for (auto& v : a) v = static_cast<uint8_t>(rng.uniform(5));
    for (auto& v : b) v = static_cast<uint8_t>(rng.uniform(5));
    learner.remember(a, action_from_index(static_cast<int>(rng.uniform(5))), -5, b, rng.uniform(10) == 0);
  }
  return bench::rate([&](long n) {
    for (long i = 0; i < n; ++i) learner.optimize();
  });
}

// Env steps per second of training, measured over `episodes` episodes from the start
// of a run (ε high, so these are the long early episodes).
double training_rate(const WorldSpec& world, const std::vector<int>& hidden, int batch, int threads) {
  TrainSpec spec;
  spec.dqn.hidden = hidden;
  spec.dqn.batch = batch;
  spec.threads = threads;
  spec.episodes = 300;
  Trainer trainer(world, spec, SeedSpec{});
  std::atomic<bool> stop{false};
  double rate = 0;
  trainer.run(stop, [&](const TrainProgress& p) { rate = p.steps_per_second; }, 1e9);
  return rate;
}

// The report's whole FindingTreat run (100,000 episodes, the shipped model's config),
// as episodes per second of wall time; the seed takes 0.8-5 hours for it.
double full_run_episodes_per_second(double& seconds) {
  const Config config = load_config(std::string(GS_SOURCE_DIR) + "/models/finding_treat/config.yaml");
  Trainer trainer(config.world, config.train, config.seeds);
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  trainer.run(stop, [](const TrainProgress& p) {
    std::fprintf(stderr, "\rfull run: episode %ld, %.0f steps/s   ", p.episode, p.steps_per_second);
  }, 5);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "\n");
  return static_cast<double>(config.train.episodes) / seconds;
}

}  // namespace

// learn_bench [OUT.json] [--full]: --full adds the report's 100,000-episode run (minutes).
int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "bench/results/learn.json";
  const bool full = argc > 2 && std::string(argv[2]) == "--full";
  const double seed_optimize = 1.0 / 1.8e-3;  // "one optimize ≈ 1.6–2.0 ms"
  std::vector<bench::Result> r;
  bench::record(r, {"optimize, FindingTreat net 10-128-128-5, B=32", "optimize", optimize_rate({128, 128}, 32),
               seed_optimize, "seed one optimize, B=32 (1.6-2.0 ms)"});
  bench::record(r, {"optimize, FindingTreat net 10-128-128-5, B=128", "optimize", optimize_rate({128, 128}, 128),
               seed_optimize, "seed one optimize, B=32 (no B=128 figure)"});
  bench::record(r, {"optimize, Spread net 10-256-128-128-5, B=32", "optimize", optimize_rate({256, 128, 128}, 32),
               seed_optimize, "seed one optimize, B=32, FindingTreat net"});
  bench::record(r, {"optimize, Spread net 10-256-128-128-5, B=128", "optimize", optimize_rate({256, 128, 128}, 128),
               seed_optimize, "seed one optimize, B=32, FindingTreat net"});
  bench::record(r, {"training, FindingTreat, B=32, 2 learners, 1 thread", "env step",
               training_rate(WorldSpec::finding_treat(), {128, 128}, 32, 1), 203,
               "seed training (DQN optimize every step, B=32)"});
  if (full) {
    double seconds = 0;
    const double rate = full_run_episodes_per_second(seconds);
    bench::record(r, {"the report's FindingTreat run: 100,000 episodes in " + std::to_string(static_cast<int>(seconds)) +
                     " s",
                 "episode", rate, 100000.0 / (0.8 * 3600), "seed: the same run in 0.8-5 hours (best case used)"});
  }
  bench::report("learning (one thread, OpenBLAS serial)", r, out);
  return 0;
}
