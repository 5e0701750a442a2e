#include "gs/sim/evaluation.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "gs/sim/session.h"

namespace gs {

void mean_ci95(const std::vector<int>& values, double& mean, double& half_width) {
  const double n = static_cast<double>(values.size());
  mean = half_width = 0;
  if (values.empty()) return;
  for (int v : values) mean += v;
  mean /= n;
  if (values.size() < 2) return;
  double ss = 0;
  for (int v : values) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (n - 1));
  // Student's t quantile (97.5%) by the Cornish-Fisher expansion around z = 1.96.
  const double z = 1.959964, df = n - 1;
  const double t = z + (z * z * z + z) / (4 * df) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * df * df);
  half_width = t * sd / std::sqrt(n);
}

ModeSession make_mode_session(EvalMode mode, double p, const WorldSpec& world, const LinkSpec& link,
                              const std::vector<std::shared_ptr<const QNetwork>>& nets, ChannelSpec channel,
                              SessionSeeds seeds, bool escape_loops) {
  if (mode == EvalMode::Belief && static_cast<int>(nets.size()) != world.scouts)
    throw std::invalid_argument("mode belief needs a model with one network per scout (it predicts its peers by them)");
  ModeSession run;
  run.link = std::make_unique<ModeLink>(link_for_mode(mode, world, link, p));
  const ModeLink& ml = *run.link;
  // The policies' seed, one way from the worlds' (as the scout processes are given it):
  // a scout's escape and random actions never see the seed its worlds come from.
  const uint64_t policies = policy_seed(seeds.world);
  const EscapeRule escape{escape_loops, policies};  // every greedy scout's, which belief scouts predict
  std::vector<Scout> scouts;
  for (int i = 0; i < world.scouts; ++i) {
    std::unique_ptr<Policy> policy;
    if (mode == EvalMode::Random)
      policy = std::make_unique<RandomPolicy>(policies, i);
    else if (!nets.empty())
      policy = std::make_unique<GreedyPolicy>(nets.at(static_cast<size_t>(i)), escape, i);
    scouts.emplace_back(i, make_receiver(mode, ml, world, link, i, nets, escape), ml.copies->clone(),
                        std::move(policy));
  }
  channel.p = ml.p;
  run.session = std::make_unique<Session>(world, std::make_unique<Guide>(make_encoder(ml), ml.copies->clone()),
                                          std::move(scouts), make_channel(channel), seeds);
  return run;
}

namespace {

struct Job {
  EvalMode mode;
  double p;
};

EvalRow run_job(const Job& job, const WorldSpec& world, const LinkSpec& link,
                const std::vector<std::shared_ptr<const QNetwork>>& nets, const EvalSpec& spec,
                std::atomic<long>& episodes_done, std::atomic<long>& steps_done) {
  const auto start = std::chrono::steady_clock::now();
  ModeSession run = make_mode_session(job.mode, job.p, world, link, nets, spec.channel,
                                      SessionSeeds{spec.seed, SeedStream::Eval, spec.noise_seed}, spec.escape_loops);
  const ModeLink& ml = *run.link;
  Session& session = *run.session;
  EvalRow row;
  row.mode = job.mode;
  row.p = ml.p;
  row.frame_bits = ml.frame_bits();
  long frames = 0, failures = 0, flipped = 0, copies = 0, holds = 0, losses = 0;
  for (int e = 0; e < spec.episodes; ++e) {
    const EpisodeResult r = session.run_episode(static_cast<uint64_t>(e), spec.max_steps);
    row.episode_steps.push_back(r.steps);
    row.episode_returns.push_back(r.team_return);
    row.episode_digests.push_back(r.play_digest);
    row.capped += r.capped ? 1 : 0;
    row.steps += r.steps;
    frames += r.frames;
    failures += r.check_failures;
    flipped += r.bits_flipped;
    copies += r.copies_sent;
    holds += r.holds;
    losses += r.losses;
    row.max_bits_per_step = std::max(row.max_bits_per_step, r.max_copies * row.frame_bits);
    episodes_done.fetch_add(1);
    steps_done.fetch_add(r.steps);
  }
  row.episodes = spec.episodes;
  mean_ci95(row.episode_steps, row.mean_steps, row.ci95);
  row.check_failure_rate = frames ? static_cast<double>(failures) / static_cast<double>(frames) : 0;
  const double bits_sent = static_cast<double>(copies) * row.frame_bits * world.scouts;
  row.bit_error_rate = bits_sent > 0 ? static_cast<double>(flipped) / bits_sent : 0;
  row.mean_copies = row.steps ? static_cast<double>(copies) / static_cast<double>(row.steps) : 0;
  row.bits_per_step = row.mean_copies * row.frame_bits;
  row.holds_per_episode = static_cast<double>(holds) / (static_cast<double>(spec.episodes) * world.scouts);
  row.losses_per_episode = static_cast<double>(losses) / static_cast<double>(spec.episodes);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace

std::vector<EvalRow> evaluate(const WorldSpec& world, const LinkSpec& link,
                              const std::vector<std::shared_ptr<const QNetwork>>& nets, const EvalSpec& spec,
                              const std::function<void(const EvalProgress&)>& progress) {
  std::vector<Job> jobs;
  for (EvalMode mode : spec.modes) {
    if (mode_needs_model(mode) && static_cast<int>(nets.size()) != world.scouts)
      throw std::invalid_argument(std::string("mode ") + mode_name(mode) + " needs a model with one network per scout");
    // Norm ignores p: one run at p = 0 stands for every p.
    if (mode == EvalMode::Norm) jobs.push_back({mode, 0});
    else
      for (double p : spec.ps) jobs.push_back({mode, p});
  }
  std::vector<EvalRow> rows(jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<long> episodes_done{0}, steps_done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      try {
        rows[j] = run_job(jobs[j], world, link, nets, spec, episodes_done, steps_done);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = std::current_exception();
      }
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, spec.threads); ++t) threads.emplace_back(worker);
  const long total = static_cast<long>(jobs.size()) * spec.episodes;
  auto report = [&] {
    progress({episodes_done.load(), total, steps_done.load(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  };
  auto last_report = start;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (failure) break;
    }
    if (episodes_done.load() >= total) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (std::chrono::steady_clock::now() - last_report >= std::chrono::seconds(1)) {
      last_report = std::chrono::steady_clock::now();
      report();
    }
  }
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  report();
  return rows;
}

}  // namespace gs
