#include "env_server_node.h"

#include <algorithm>
#include <cstdio>

#include "cli/json_file.h"

#include "gs/base/rng.h"

namespace gs::node {

namespace {

std::string role_name(uint16_t r) {
  if (r == kRoleGuide) return "guide";
  if (r == kRoleProxy) return "proxy";
  return "scout " + std::to_string(r);
}

wire::EpisodeControl control(wire::ControlKind kind) {
  wire::EpisodeControl c;
  c.kind = static_cast<uint8_t>(kind);
  c.sender = kRoleEnvServer;
  return c;
}

}  // namespace

std::string journal_header(const EnvServerSettings& s) {
  gs::json::Json j = {{"journal", 2}, {"config", s.config_source}, {"mode", mode_name(s.mode)},
                      {"p", s.p},       {"seed", s.seed},            {"episodes", s.episodes},
                      {"max_steps", s.max_steps}};
  if (s.train) j["train"] = true;  // absent in an evaluation's, so those headers stay as they were
  return gs::json::line(j);
}

EnvServerNode::EnvServerNode(EnvServerSettings settings, EpisodeStore& store)
    : s_(std::move(settings)), store_(store), world_(s_.world), runs_(store.open(journal_header(s_))),
      resumed_from_(static_cast<long>(runs_.size())),
      policy_seed_(s_.train ? learners_seed(s_.seed) : policy_seed(s_.seed)),
      roll_(Roll::of_scouts(s_.world.scouts)) {
  for (const auto& e : runs_) resumed_steps_ += e.steps;
  const int scouts = s_.world.scouts;
  ports_.in = {{topics::kScoutAction, transport::WireType::ScoutAction, topics::data_qos(), scouts, "scouts"},
               {topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), 0, ""}};
  ports_.out = {{topics::kWorldState, transport::WireType::WorldState, topics::data_qos(), 1, "guide"},
                {topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), scouts, "scouts"},
                {topics::kRunControl, transport::WireType::EpisodeControl, topics::control_qos(), 2, "guide and proxy"},
                {topics::kViewWorld, transport::WireType::WorldState, topics::stats_qos(), 0, ""},
                {topics::kRunStats, transport::WireType::RunStats, topics::stats_qos(), 0, ""}};
  expected_ = {kRoleGuide, kRoleProxy};
  for (int i = 1; i <= scouts; ++i) expected_.insert(static_cast<uint16_t>(i));
  chosen_.assign(static_cast<size_t>(scouts), Action::Stay);
  have_.assign(static_cast<size_t>(scouts), 0);
}

void EnvServerNode::start(Context& cx) {
  if (resumed_from_ > 0) cx.log("journal: %ld episodes done; going on from episode %ld", resumed_from_, resumed_from_);
  ready_deadline_ = cx.now() + s_.ready_timeout;
  next_wait_log_ = cx.now() + std::chrono::seconds(1);
}

void EnvServerNode::on_sample(int port, SampleView sample, const transport::SampleOrigin&, Context& cx) {
  if (port == kControlIn) {
    const auto& c = sample.as<wire::EpisodeControl>();
    if (phase_ == Phase::WaitingReady && c.kind == static_cast<uint8_t>(wire::ControlKind::Ready)) on_ready(c, cx);
  } else if (port == kActions && phase_ == Phase::Running) {
    on_action(sample.as<wire::ScoutAction>(), cx);
  }
}

void EnvServerNode::on_ready(const wire::EpisodeControl& c, Context& cx) {
  if (!expected_.count(c.sender)) return;
  ready_.insert(c.sender);
  if (ready_ != expected_) return;
  cx.log("all %zu processes ready; running", expected_.size() + 1);  // the others and this one
  cx.stop_reading(kControlIn);  // READY was all it read; its own START and END would come back
  begin_run(cx);
}

std::string EnvServerNode::missing_ready() const {
  std::string missing;
  for (uint16_t r : expected_)
    if (!ready_.count(r)) missing += (missing.empty() ? "" : ", ") + role_name(r);
  return missing;
}

void EnvServerNode::begin_run(Context& cx) {
  phase_ = Phase::Running;
  run_start_ = last_progress_ = cx.now();
  next_stats_ = cx.now() + s_.stats_every;
  episode_ = static_cast<uint32_t>(resumed_from_);
  if (complete()) {  // the store holds the whole run
    phase_ = Phase::Done;
    run_end_ = run_start_;
    return cx.finish(0);
  }
  start_episode(cx);
}

// The state goes first: the guide encodes it while the scouts hear the episode begin
// (a scout holds a frame that overtakes its START). Between episodes one NEXT (the
// last one's END and this one's START) goes to every process, not two samples.
void EnvServerNode::start_episode(Context& cx, const wire::EpisodeControl* ended) {
  wire::EpisodeControl begin = ended ? *ended : control(wire::ControlKind::Start);
  if (ended) begin.kind = static_cast<uint8_t>(wire::ControlKind::Next);
  else begin.episode = episode_;
  begin.seed = policy_seed_;
  if (s_.train) begin.epsilon = epsilon_for(static_cast<long>(episode_), *s_.train);
  world_.reset(episode_seed(s_.train ? SeedStream::Train : SeedStream::Eval, s_.seed, episode_));
  rec_ = EpisodeRecord{};
  rec_.episode = episode_;
  t_ = 0;
  reward_ = 0;
  ending_sent_ = false;
  publish_state(cx);
  cx.write(kControlOut, begin);
  if (!ended) cx.write(kRunControlOut, begin);  // the run's start: what the guide's and proxy's gates bind to
}

void EnvServerNode::publish_state(Context& cx, wire::Ending ending) {
  world_.observe(fields_);
  const wire::WorldState state{episode_, static_cast<uint32_t>(t_), reward_,
                               static_cast<uint8_t>(world_.items_in_play()),
                               std::vector<uint8_t>(fields_.begin(), fields_.end()), static_cast<uint8_t>(ending)};
  cx.write(kState, state);
  if (s_.view_every > 0 && episode_ % s_.view_every == 0) cx.write(kViewWorld, state);
  std::fill(have_.begin(), have_.end(), 0);
  std::fill(chosen_.begin(), chosen_.end(), Action::Stay);
  got_ = 0;
  step_deadline_ = cx.now() + s_.step_timeout;
}

void EnvServerNode::on_action(const wire::ScoutAction& a, Context& cx) {
  const int scouts = s_.world.scouts;
  if (a.scout < 1 || a.scout > scouts)
    return drops_.drop(cx, topics::kScoutAction,
                       "scout: " + std::to_string(a.scout) + ", not 1 to " + std::to_string(scouts));
  if (a.action >= kActionCount)
    return drops_.drop(cx, topics::kScoutAction, "action: " + std::to_string(a.action) + ", not 0 to 4");
  const auto i = static_cast<size_t>(a.scout - 1);
  if (roll_.silent(a.scout) && a.episode == episode_) {  // even a late action says it is alive again
    roll_.heard(a.scout);
    cx.log("scout %u back at episode %u step %d", a.scout, episode_, t_);
  }
  if (a.episode != episode_ || a.step != static_cast<uint32_t>(t_))  // late (after a timeout), or never asked for
    return drops_.drop(cx, topics::kScoutAction, "episode/step: " + std::to_string(a.episode) + "/" +
                                                     std::to_string(a.step) + " is not the step in progress");
  if (have_[i]) return;
  have_[i] = 1;
  chosen_[i] = action_from_index(a.action);
  ++got_;
  if (present_all_in()) advance(cx);
}

// A scout that misses a step goes silent (node::Roll): later steps do not wait for it
// (its action is STAY) until it acts again. With every scout silent (the guide or the
// proxy is down) each step still waits out the timeout, for the link to come back.
bool EnvServerNode::present_all_in() const {
  return !roll_.all_silent() && !roll_.waiting([&](uint16_t id) { return have_[id - 1u] != 0; });
}

// Counts the step's missing actions; true when a scout went missing just now.
bool EnvServerNode::mark_missing(Context& cx) {
  for (uint8_t h : have_) rec_.missed += h ? 0 : 1;
  const auto newly = roll_.time_out([&](uint16_t id) { return have_[id - 1u] != 0; });
  for (uint16_t id : newly)
    cx.log("scout %u missing at episode %u step %d (no action in %lld ms): %s", id, episode_, t_,
           static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(s_.step_timeout).count()),
           s_.abort_on_missing ? "the episode is aborted" : "it stays until it acts again");
  return !newly.empty();
}

// Every present scout's action is in, or the step timed out: step the world (or,
// training, with every answer to the last state in, end the episode).
void EnvServerNode::advance(Context& cx) {
  const bool aborting = mark_missing(cx) && s_.abort_on_missing && !ending_sent_;
  if (aborting || ending_sent_) {
    rec_.aborted = aborting;
    return end_episode(cx);
  }
  const StepOutcome out = world_.step(chosen_);
  reward_ = out.reward;
  rec_.team_return += out.reward;
  rec_.steps = t_ + 1;
  rec_.play_digest = world_.play_digest();
  const bool over = out.done || t_ + 1 >= s_.max_steps;
  if (over && !s_.train) return end_episode(cx);
  ++t_;
  ending_sent_ = over;
  publish_state(cx, !over ? wire::Ending::Running : out.done ? wire::Ending::Done : wire::Ending::Capped);
}

void EnvServerNode::end_episode(Context& cx) {
  rec_.capped = !world_.done() && !rec_.aborted;
  total_steps_ += rec_.steps;
  wire::EpisodeControl end = control(wire::ControlKind::End);
  end.episode = episode_;
  end.seed = policy_seed_;
  end.steps = static_cast<uint32_t>(rec_.steps);
  end.capped = rec_.capped;
  end.team_return = rec_.team_return;
  end.missed_actions = static_cast<uint32_t>(rec_.missed);
  store_.append(rec_);  // kept before anyone hears it ended
  runs_.push_back(rec_);
  log_progress(cx);
  if (complete()) {
    cx.write(kControlOut, end);
    phase_ = Phase::Done;
    run_end_ = cx.now();
    return cx.finish(0);
  }
  ++episode_;
  start_episode(cx, &end);
}

void EnvServerNode::log_progress(Context& cx) {
  const long done = static_cast<long>(runs_.size());
  if (cx.now() - last_progress_ <= std::chrono::seconds(2) && done != s_.episodes) return;
  last_progress_ = cx.now();
  const double s = std::chrono::duration<double>(last_progress_ - run_start_).count();
  cx.log("episode %ld/%ld%s, %.0f steps/s, ETA %.0f s", done, s_.episodes, training_progress().c_str(),
         s > 0 ? static_cast<double>(total_steps_) / s : 0,
         s / static_cast<double>(done - resumed_from_) * static_cast<double>(s_.episodes - done));
}

void EnvServerNode::publish_run_stats(Context& cx) {
  next_stats_ = cx.now() + s_.stats_every;
  wire::RunStats r;
  r.episodes = runs_.size();
  r.total_episodes = static_cast<uint64_t>(s_.episodes);
  const long steps = resumed_steps_ + total_steps_;
  r.steps = static_cast<uint64_t>(steps);
  r.mean_steps = runs_.empty() ? 0 : static_cast<double>(steps) / static_cast<double>(runs_.size());
  const double s = std::chrono::duration<double>(cx.now() - run_start_).count();
  r.steps_per_second = s > 0 ? static_cast<double>(total_steps_) / s : 0;
  cx.write(kRunStats, r);
}

// Training: the mean steps of the last 1,000 episodes and ε, as gs-train prints them.
std::string EnvServerNode::training_progress() const {
  if (!s_.train || runs_.empty()) return "";
  const size_t window = std::min<size_t>(1000, runs_.size());
  long sum = 0;
  for (size_t i = runs_.size() - window; i < runs_.size(); ++i) sum += runs_[i].steps;
  char text[96];
  std::snprintf(text, sizeof text, ", mean steps (last 1000) %.2f, eps %.3f", static_cast<double>(sum) / static_cast<double>(window),
                epsilon_for(static_cast<long>(runs_.size()), *s_.train));
  return text;
}

std::optional<Time> EnvServerNode::next_timer() const {
  if (phase_ == Phase::WaitingReady) return std::min(ready_deadline_, next_wait_log_);
  const bool stats = phase_ == Phase::Running && s_.stats_every > Time{};
  if (phase_ == Phase::Running && got_ < s_.world.scouts) return stats ? std::min(step_deadline_, next_stats_) : step_deadline_;
  if (stats) return next_stats_;
  return std::nullopt;
}

void EnvServerNode::on_timer(Context& cx) {
  if (phase_ == Phase::Running) {
    if (s_.stats_every > Time{} && cx.now() >= next_stats_) publish_run_stats(cx);
    if (cx.now() >= step_deadline_ && got_ < s_.world.scouts) advance(cx);
    return;
  }
  if (phase_ != Phase::WaitingReady) return;
  if (cx.now() >= ready_deadline_) {
    cx.log("gave up: not every process became ready in %lld s (not yet %s)",
           static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(s_.ready_timeout).count()),
           missing_ready().c_str());
    phase_ = Phase::Done;
    return cx.finish(3);
  }
  cx.log("waiting for ready: not yet %s", missing_ready().c_str());
  next_wait_log_ = cx.now() + std::chrono::seconds(1);
}

double EnvServerNode::seconds_running() const {
  return phase_ == Phase::WaitingReady ? 0.0 : std::chrono::duration<double>(run_end_ - run_start_).count();
}

void EnvServerNode::stop(Context& cx) {
  if (phase_ == Phase::Running) run_end_ = cx.now();
  cx.write(kControlOut, control(wire::ControlKind::Shutdown));
  cx.write(kRunControlOut, control(wire::ControlKind::Shutdown));
  if (drops_.total() > 0) cx.log("dropped: %s", drops_.summary().c_str());
}

}  // namespace gs::node
