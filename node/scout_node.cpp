#include "scout_node.h"

#include "gs/base/rng.h"
#include "gs/link/vote.h"
#include "link_wire.h"
#include "roles.h"

namespace gs::node {

namespace {

std::vector<uint16_t> peer_ids(int scouts, int id) {
  std::vector<uint16_t> peers;
  for (int peer = 1; peer <= scouts; ++peer)
    if (peer != id) peers.push_back(static_cast<uint16_t>(peer));
  return peers;
}

long long millis(Time t) { return static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(t).count()); }

}  // namespace

ScoutNode::ScoutNode(ScoutSettings settings)
    : s_(std::move(settings)),
      rx_topic_(topics::link_rx(s_.id)),
      link_(link_for_mode(s_.mode, s_.shape, s_.link, s_.p)),
      exchange_(mode_locks(s_.mode)),
      frame_bits_(link_.frame_bits()),
      // The coded link's frames are at most its cap of blocks.
      max_copies_(link_.coded ? link_.coded->max_copies() : kMaxCopies),
      roll_(peer_ids(s_.shape.scouts, s_.id)) {
  const int scouts = s_.shape.scouts, id = s_.id;
  ports_.in = {{topics::link_rx(id), transport::WireType::LinkFrame, topics::data_qos(), 1, "proxy"},
               {topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), 1, "env server"}};
  ports_.out = {{topics::kScoutAction, transport::WireType::ScoutAction, topics::data_qos(), 1, "env server"},
                {topics::kCopyAdjust, transport::WireType::CopyAdjust, topics::data_qos(), 1, "guide"},
                {topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), 0, ""},
                {topics::kScoutStats, transport::WireType::ScoutStats, topics::stats_qos(), 0, ""},
                {topics::kViewScout, transport::WireType::ScoutView, topics::stats_qos(), 0, ""}};
  if (!exchange_) return;
  // Belief: this scout's feedback to its peers, and theirs, on per-scout topics.
  for (uint16_t peer : peer_ids(scouts, id))
    ports_.in.push_back({topics::link_feedback(peer), transport::WireType::CopyAdjust, topics::data_qos(), 1,
                         "scout " + std::to_string(peer)});
  ports_.out.push_back({topics::link_feedback(id), transport::WireType::CopyAdjust, topics::data_qos(), scouts - 1, "peers"});
}

void ScoutNode::start(Context& cx) {
  cx.write(kControlOut, ready(static_cast<uint16_t>(s_.id)));
  cx.log("ready");
  next_stats_ = cx.now() + s_.stats_every;
}

void ScoutNode::build_scout(uint64_t policy_seed, Context& cx) {
  const int index = s_.id - 1;
  const EscapeRule escape{true, policy_seed};  // gs-eval's: every scout escapes loops
  std::unique_ptr<Policy> policy;  // none while training: the learner chooses
  if (s_.learner) {
    learner_ = s_.learner(learner_seed(policy_seed, index));
    next_checkpoint_ = learner_->resumed_at() + s_.checkpoint_every;
    if (learner_->resumed_at() > 0) cx.log("learner resumed from its checkpoint at episode %ld", learner_->resumed_at());
  } else if (s_.mode == EvalMode::Random) {
    policy = std::make_unique<RandomPolicy>(policy_seed, index);
  } else {
    policy = std::make_unique<GreedyPolicy>(s_.nets.at(static_cast<size_t>(index)), escape, index);
  }
  scout_ = std::make_unique<Scout>(index, make_receiver(s_.mode, link_, s_.shape, s_.link, index, s_.nets, escape),
                                   link_.copies->clone(), std::move(policy));
  policy_seed_ = policy_seed;
}

void ScoutNode::on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) {
  if (port == kFrames) return on_frame(sample.as<wire::LinkFrame>(), cx);
  if (port == kControl) return on_control(sample.as<wire::EpisodeControl>(), from, cx);
  on_peer(sample.as<wire::CopyAdjust>(), cx);
}

void ScoutNode::on_frame(const wire::LinkFrame& f, Context& cx) {
  if (episode_ && f.episode == *episode_) return act_on(f, cx);
  hold_early(f, cx);
}

// A frame may overtake its episode's START (they come by different paths): keep it,
// if well formed and of the next episode, until then.
void ScoutNode::hold_early(const wire::LinkFrame& f, Context& cx) {
  if (const std::string bad = unpack_copies(f, frame_bits_, copies_); !bad.empty())
    return drops_.drop(cx, rx_topic_, bad);
  const bool next = last_started_ ? f.episode == *last_started_ + 1 : true;
  if (!next || early_.size() >= 64)
    return drops_.drop(cx, rx_topic_, "episode: " + std::to_string(f.episode) + " is not running nor next");
  early_.push_back(f);
}

void ScoutNode::act_on(const wire::LinkFrame& f, Context& cx) {
  if (const std::string bad = unpack_copies(f, frame_bits_, copies_, &erased_); !bad.empty())
    return drops_.drop(cx, rx_topic_, bad);
  if (f.copies > max_copies_)
    return drops_.drop(cx, rx_topic_, "copies: " + std::to_string(f.copies) + " blocks, at most " + std::to_string(max_copies_));
  if (f.ending > (learner_ ? static_cast<uint8_t>(wire::Ending::Capped) : 0))
    return drops_.drop(cx, rx_topic_, "ending: " + std::to_string(f.ending) +
                                          (learner_ ? ", not 0 to 2" : ", but only a training run's last frames end"));
  // A frame for a step already acted on with its frame is stale. One for a step
  // acted on as lost is not: the env server may not have moved on (it was waiting
  // for another scout), so act on it, and the lockstep is whole again.
  if (last_framed_ && f.step <= *last_framed_)
    return drops_.drop(cx, rx_topic_, "step: " + std::to_string(f.step) + " was acted on already");
  last_framed_ = f.step;
  if (erasing_) {
    cx.log("frames again from episode %u step %u", f.episode, f.step);
    erasing_ = false;
  }
  // Another scout's broadcast shows as a new V in the frame: adopt it.
  if (f.copies != scout_->copies()) scout_->on_adjust(f.copies);
  ending_ = static_cast<wire::Ending>(f.ending);
  scout_->receive(copies_.data(), f.copies, erased_.empty() ? nullptr : erased_.data());
  after_receive(f.episode, f.step, cx);
  try_decide(false, cx);
}

// The step's feedback is out; act now, or once every peer's is in (or late).
void ScoutNode::after_receive(uint32_t episode, uint32_t step, Context& cx) {
  const Feedback& f = scout_->feedback();
  const wire::CopyAdjust signal{episode, step, static_cast<uint16_t>(s_.id), scout_->last_passed(),
                                static_cast<uint8_t>(f.copies), f.locked};
  if (mode_feedback(s_.mode)) cx.write(kAdjust, signal);  // norm and noised: nothing to adjust
  if (exchange_) cx.write(kFeedback, signal);
  if (!exchange_) return act_now({episode, step}, cx);
  awaiting_ = StepKey{episode, step};
  awaiting_since_ = cx.now();
}

void ScoutNode::try_decide(bool timed_out, Context& cx) {
  if (!awaiting_) return;
  auto& heard = peer_feedback_[*awaiting_];
  auto spoke = [&](uint16_t peer) { return heard.count(peer) > 0; };
  if (roll_.waiting(spoke) && !timed_out) return;
  if (timed_out)
    for (uint16_t peer : roll_.time_out(spoke))
      cx.log("episode %u step %u: no feedback from scout %u in %lld ms; acting on its last lock, not waiting "
             "for it until it is heard again", awaiting_->first, awaiting_->second, peer, millis(s_.peer_timeout));
  for (const auto& [peer, f] : heard) scout_->on_peer_feedback(peer - 1, f);  // V comes in the frame header
  const StepKey at = *awaiting_;
  awaiting_.reset();
  peer_feedback_.erase(peer_feedback_.begin(), peer_feedback_.upper_bound(at));
  act_now(at, cx);
}

// A training episode's last frame asks for no action: the scout learns from it and
// answers STAY, which tells the env server it has (the next episode waits for that).
void ScoutNode::act_now(StepKey at, Context& cx) {
  const bool last = ending_ != wire::Ending::Running;
  if (last) learn_ending();
  const Action a = last ? Action::Stay : decide(at, cx);
  cx.write(kAction, wire::ScoutAction{at.first, at.second, static_cast<uint16_t>(s_.id),
                                      static_cast<uint8_t>(action_index(a))});
  if (last) return next_step_.reset();  // no frame is due until the next START
  next_step_ = at.second + 1;
  due_since_ = cx.now();
}

// The step's action, by the learner or the scout's policy; in a viewed episode what
// the scout acted on goes to the view too (asked before deciding: the receiver is
// asked once a step, and the scout keeps its answer until it decides).
Action ScoutNode::decide(StepKey at, Context& cx) {
  if (s_.view_every <= 0 || at.first % s_.view_every != 0) return learner_ ? learn_and_choose() : scout_->decide();
  const Fields* seen = scout_->observation();
  wire::ScoutView v;
  v.scout = static_cast<uint16_t>(s_.id);
  v.episode = at.first;
  v.step = at.second;
  if (seen) v.fields.assign(seen->begin(), seen->end());
  v.check_passed = scout_->last_passed();
  v.locked = scout_->feedback().locked;
  v.copies = static_cast<uint8_t>(scout_->copies());
  const Action a = learner_ ? learn_and_choose() : scout_->decide();
  v.action = static_cast<uint8_t>(action_index(a));
  cx.write(kView, v);
  return a;
}

// As gs-train's Trainer does for each learner: the transition into this step's
// observation (with the reward its frame carried) is stored and learned from, then
// the learner chooses on the observation. The receiver hears the choice.
Action ScoutNode::learn_and_choose() {
  const Fields* seen = scout_->observation();
  if (!seen) return scout_->decide(Action::Stay);  // holding for the team's lock: belief's, which does not train
  if (acted_) learner_->learn(acted_->observation, acted_->action, static_cast<float>(scout_->reward()), *seen, false);
  const Action chosen = learner_->act(*seen, epsilon_);
  acted_ = Acted{*seen, chosen};
  scout_->decide(chosen);
  return chosen;
}

void ScoutNode::learn_ending() {
  const Fields* seen = scout_->observation();
  if (learner_ && acted_ && seen)
    learner_->learn(acted_->observation, acted_->action, static_cast<float>(scout_->reward()), *seen,
                    ending_ == wire::Ending::Done);
  acted_.reset();
  ending_ = wire::Ending::Running;
  // Counted here, not at END: the env server waits for this frame's answer, not for its
  // END (nor its SHUTDOWN) to arrive before it stops.
  if (episode_) episodes_learned_ = std::max(episodes_learned_, *episode_ + 1);
}

void ScoutNode::on_peer(const wire::CopyAdjust& a, Context& cx) {
  static const std::string topic = "gs/link/feedback/*";  // any peer's
  const int scouts = s_.shape.scouts;
  if (a.scout < 1 || a.scout > scouts || a.scout == s_.id)
    return drops_.drop(cx, topic, "scout: " + std::to_string(a.scout) + ", not a peer (1 to " + std::to_string(scouts) +
                                      ", not " + std::to_string(s_.id) + ")");
  const StepKey at{a.episode, a.step};
  roll_.heard(a.scout);  // heard, even if late: wait for it again from the next step
  const bool past = episode_ && (a.episode < *episode_ ||
                                 (a.episode == *episode_ && next_step_ &&
                                  a.step < (awaiting_ ? awaiting_->second : *next_step_)));
  const std::string when = std::to_string(a.episode) + "/" + std::to_string(a.step);
  if (past) return drops_.drop(cx, topic, "episode/step: " + when + " is past");
  if (peer_feedback_.size() >= 256 && !peer_feedback_.count(at))
    return drops_.drop(cx, topic, "episode/step: " + when + " is too far ahead");
  peer_feedback_[at][a.scout] = Feedback{0, a.locked};
  try_decide(false, cx);
}

void ScoutNode::on_control(const wire::EpisodeControl& c, const transport::SampleOrigin& from, Context& cx) {
  if (std::string why = gate_.admit(c, from); !why.empty()) return drops_.drop(cx, topics::kEpisodeControl, why);
  if (c.kind > static_cast<uint8_t>(wire::ControlKind::Next))
    return drops_.drop(cx, topics::kEpisodeControl, "kind: " + std::to_string(c.kind) + ", not 0 to 4");
  const auto kind = static_cast<wire::ControlKind>(c.kind);
  if (kind == wire::ControlKind::Start) return begin_episode(c, cx);
  if (wire::ends_episode(c)) {
    episode_.reset();
    next_step_.reset();
  }
  if (kind == wire::ControlKind::Next) {
    begin_episode(wire::start_in(c), cx);
  } else if (kind == wire::ControlKind::Shutdown) {
    cx.finish(0);
  }
}

void ScoutNode::begin_episode(const wire::EpisodeControl& c, Context& cx) {
  if (policy_seed_ && *policy_seed_ != c.seed)
    cx.log("a new policy seed from the env server (a new run): the scout starts afresh");
  if (!policy_seed_ || *policy_seed_ != c.seed) build_scout(c.seed, cx);
  episode_ = c.episode;
  last_started_ = c.episode;
  scout_->begin_episode(c.episode);
  if (learner_) begin_learning(c, cx);
  awaiting_.reset();
  peer_feedback_.erase(peer_feedback_.begin(), peer_feedback_.lower_bound(StepKey{c.episode, 0}));
  next_step_ = 0;
  last_framed_.reset();
  due_since_ = cx.now();
  std::deque<wire::LinkFrame> waiting;
  waiting.swap(early_);
  for (const auto& held : waiting)
    if (held.episode == *episode_) act_on(held, cx);
}

// The episode's ε, and a checkpoint every checkpoint_every episodes (the state
// after the episodes before this one). A restarted scout's replayed STARTs of
// episodes before its checkpoint's write nothing.
void ScoutNode::begin_learning(const wire::EpisodeControl& c, Context& cx) {
  epsilon_ = c.epsilon;
  acted_.reset();
  ending_ = wire::Ending::Running;
  if (static_cast<long>(c.episode) < next_checkpoint_) return;
  learner_->checkpoint(c.episode);
  next_checkpoint_ = static_cast<long>(c.episode) + s_.checkpoint_every;
  cx.log("learner: checkpoint at episode %u", c.episode);
}

void ScoutNode::act_on_erasure(Context& cx) {
  if (!erasing_)
    cx.log("no frame for episode %u step %u in %lld ms: acting on erasures", *episode_, *next_step_,
           millis(s_.erasure_after));
  erasing_ = true;
  scout_->receive_erasure();
  after_receive(*episode_, *next_step_, cx);
  try_decide(false, cx);
}

std::optional<Time> ScoutNode::next_timer() const {
  Time next = next_stats_;
  if (awaiting_) next = std::min(next, awaiting_since_ + s_.peer_timeout);
  if (episode_ && next_step_ && !awaiting_) next = std::min(next, due_since_ + s_.erasure_after);
  return next;
}

void ScoutNode::on_timer(Context& cx) {
  const Time now = cx.now();
  if (awaiting_ && now - awaiting_since_ >= s_.peer_timeout) try_decide(true, cx);
  if (episode_ && next_step_ && !awaiting_ && now - due_since_ >= s_.erasure_after) act_on_erasure(cx);
  if (now < next_stats_) return;
  next_stats_ = now + s_.stats_every;
  const ScoutCounters n = scout_ ? scout_->counters() : ScoutCounters{};
  const int copies = scout_ ? scout_->copies() : link_.copies->copies();
  cx.write(kStats, wire::ScoutStats{static_cast<uint16_t>(s_.id), static_cast<uint64_t>(n.frames),
                                    static_cast<uint64_t>(n.failures), static_cast<uint8_t>(copies)});
}

void ScoutNode::stop(Context& cx) {
  if (learner_) {
    learner_->checkpoint(episodes_learned_);
    learner_->save_model(episodes_learned_);
    cx.log("learner: model and checkpoint written after %u episodes", episodes_learned_);
  }
  const ScoutCounters n = scout_ ? scout_->counters() : ScoutCounters{};
  cx.log("stopped: %ld frames voted, %ld failed the check, %ld steps acted on erasures; dropped: %s", n.frames,
         n.failures, n.erasures, drops_.summary().c_str());
}

}  // namespace gs::node
