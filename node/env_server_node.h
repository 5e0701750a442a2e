#pragma once
// The env server's logic: owns the world and runs the episodes in lockstep. It waits
// until every other process has said READY, then each step publishes the state (to
// the guide only), waits for every present scout's action (a missing one becomes
// STAY, or aborts the episode, as the policy says), and steps the world. Every
// finished episode goes to the store first, so a restart goes on after it.
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gs/base/spec.h"
#include "gs/sim/evaluation.h"
#include "gs/world/world.h"
#include "drop_log.h"
#include "episode_store.h"
#include "machine.h"
#include "roles.h"
#include "roll.h"

namespace gs::node {

struct EnvServerSettings {
  WorldSpec world;
  std::string config_source;  // names the run in the journal
  EvalMode mode = EvalMode::Crc;
  double p = 0;
  uint64_t seed = 1;  // the evaluation seed: episode e's world is episode_seed(Eval, seed, e)
  long episodes = 100;
  int max_steps = 5000;
  Time step_timeout = std::chrono::seconds(2);  // a scout's action this late is missing
  bool abort_on_missing = false;                // else a missing action is STAY
  Time ready_timeout = std::chrono::seconds(60);
  // Training (launch/run --train): the worlds come from the training stream (seed is
  // then seeds.train), START carries the learners' seed and the episode's ε by this
  // schedule, and each episode's last state goes out too (ending done or capped), for
  // the scouts to learn from; every present scout answers it before the next episode.
  std::optional<TrainSpec> train;
  long view_every = 0;  // every view_every-th episode's states also go to gs/view/world (0: none)
  Time stats_every{};  // how often RunStats go to gs/run/stats (0: never; the process: every 500 ms)
};

class EnvServerNode : public Node {
 public:
  // Opens the store (its errors are thrown here, before the run).
  EnvServerNode(EnvServerSettings settings, EpisodeStore& store);
  enum InPort { kActions, kControlIn };
  enum OutPort { kState, kControlOut, kRunControlOut, kViewWorld, kRunStats };

  const Ports& ports() const override { return ports_; }
  void start(Context& cx) override;
  void on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) override;
  std::optional<Time> next_timer() const override;
  void on_timer(Context& cx) override;
  void stop(Context& cx) override;

  const std::vector<EpisodeRecord>& runs() const { return runs_; }
  bool complete() const { return static_cast<long>(runs_.size()) >= s_.episodes; }
  long steps_this_run() const { return total_steps_; }  // a resumed run's earlier steps are the store's
  long resumed_from() const { return resumed_from_; }
  double seconds_running() const;  // from every process READY to the last episode's end (or the stop)

 private:
  enum class Phase { WaitingReady, Running, Done };
  void on_ready(const wire::EpisodeControl& c, Context& cx);
  std::string missing_ready() const;
  void begin_run(Context& cx);
  void start_episode(Context& cx, const wire::EpisodeControl* ended = nullptr);  // ended: NEXT, else START
  void publish_state(Context& cx, wire::Ending ending = wire::Ending::Running);
  void on_action(const wire::ScoutAction& a, Context& cx);
  bool present_all_in() const;
  void advance(Context& cx);
  bool mark_missing(Context& cx);
  void end_episode(Context& cx);
  void log_progress(Context& cx);
  void publish_run_stats(Context& cx);
  std::string training_progress() const;

  EnvServerSettings s_;
  EpisodeStore& store_;
  Ports ports_;
  World world_;
  std::vector<EpisodeRecord> runs_;  // this run's, the store's first
  long resumed_from_ = 0, total_steps_ = 0;
  long resumed_steps_ = 0;  // the store's episodes' steps, counted once
  uint64_t policy_seed_;  // what START and END carry: the scouts' policies', from which no world can be drawn
  Phase phase_ = Phase::WaitingReady;
  std::set<uint16_t> ready_, expected_;
  Time ready_deadline_{}, next_wait_log_{}, step_deadline_{}, run_start_{}, run_end_{}, last_progress_{}, next_stats_{};
  uint32_t episode_ = 0;
  int t_ = 0, got_ = 0, reward_ = 0;
  bool ending_sent_ = false;  // training: the episode's last state is out, its answers awaited
  EpisodeRecord rec_;
  std::vector<Action> chosen_;
  std::vector<uint8_t> have_;
  Roll roll_;  // the scouts a step waits for: one that missed a step goes silent until it acts
  Fields fields_;
  DropLog drops_;
};

// The run as one line of JSON: the journal's header.
std::string journal_header(const EnvServerSettings& s);

}  // namespace gs::node
