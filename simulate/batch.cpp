#include "batch.h"

#include <map>
#include <sstream>

namespace gs::simulate {

namespace {

// A run and what gs-eval plays for it, built once per (mode, p) and shared by its schedules.
struct PreparedRun {
  RunSpec run;
  std::vector<ReferenceEpisode> reference;
};

class Runs {
 public:
  explicit Runs(const BatchSpec& spec) : spec_(spec), config_(load_config(spec.config_path)) {}

  const PreparedRun& get(EvalMode mode, double p) {
    auto key = std::make_pair(static_cast<int>(mode), p);
    auto it = runs_.find(key);
    if (it != runs_.end()) return it->second;
    PreparedRun r;
    r.run.config = config_;
    r.run.mode = mode;
    r.run.p = mode_p(mode, p);
    r.run.eval_seed = config_.seeds.eval;
    r.run.episodes = spec_.episodes;
    r.run.max_steps = spec_.max_steps;
    r.run.abort_on_missing = spec_.abort_on_missing;
    if (mode_needs_model(mode)) r.run.nets = nets();
    r.reference = reference_episodes(r.run);
    return runs_.emplace(key, std::move(r)).first->second;
  }

 private:
  const std::vector<std::shared_ptr<const QNetwork>>& nets() {
    if (nets_.empty()) nets_ = load_model(config_.model_dir, config_.world.scouts);
    return nets_;
  }

  const BatchSpec& spec_;
  Config config_;
  std::vector<std::shared_ptr<const QNetwork>> nets_;
  std::map<std::pair<int, double>, PreparedRun> runs_;
};

ScheduleResult play(Runs& runs, EvalMode mode, Fault fault, double p, uint64_t seed, std::FILE* trace) {
  const PreparedRun& r = runs.get(mode, p);
  Simulation sim(r.run, r.reference, seed, fault, trace);
  return {mode, fault, p, seed, sim.run()};
}

}  // namespace

BatchSummary run_batch(const BatchSpec& spec, const std::function<void(long, long)>& on_progress) {
  Runs runs(spec);
  BatchSummary summary;
  std::map<std::string, long> kinds;
  const size_t nm = spec.modes.size(), nf = spec.faults.size(), np = spec.ps.size();
  for (long i = 0; i < spec.schedules; ++i) {
    const auto k = static_cast<size_t>(i);
    const EvalMode mode = spec.modes[k % nm];
    const Fault fault = spec.faults[(k / nm) % nf];
    const double p = spec.ps[(k / (nm * nf)) % np];
    ScheduleResult r = play(runs, mode, fault, p, spec.first_seed + static_cast<uint64_t>(i), nullptr);
    ++summary.schedules;
    summary.events += r.outcome.events;
    summary.digests.push_back(r.outcome.trace_digest);
    ++kinds[std::string(mode_name(mode)) + "/" + fault_name(fault)];
    if (!r.outcome.ok) {
      ++summary.failed;
      if (summary.failures.size() < 10) summary.failures.push_back(std::move(r));
    }
    if (on_progress && ((i + 1) % 500 == 0 || i + 1 == spec.schedules)) on_progress(i + 1, spec.schedules);
  }
  summary.per_kind.assign(kinds.begin(), kinds.end());
  return summary;
}

uint64_t fold_digests(const std::vector<uint64_t>& digests, size_t n) {
  uint64_t folded = 0;
  for (size_t i = 0; i < std::min(n, digests.size()); ++i) folded = hash_combine(folded, digests[i]);
  return folded;
}

ScheduleResult run_one(const BatchSpec& spec, EvalMode mode, Fault fault, double p, uint64_t seed, std::FILE* trace) {
  Runs runs(spec);
  return play(runs, mode, fault, p, seed, trace);
}

std::string replay_command(const BatchSpec& spec, const ScheduleResult& r) {
  std::ostringstream s;
  s << "gs-simulate --config " << spec.config_path << " --mode " << mode_name(r.mode) << " --fault "
    << fault_name(r.fault) << " --p " << r.p << " --episodes " << spec.episodes << " --max-steps " << spec.max_steps
    << (spec.abort_on_missing ? " --on-missing abort" : "") << " --seed " << r.seed << " --trace";
  return s.str();
}

}  // namespace gs::simulate
