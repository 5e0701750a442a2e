#include "gs/sim/session.h"

#include <algorithm>
#include <stdexcept>

namespace gs {

Session::Session(const WorldSpec& spec, std::unique_ptr<Guide> guide, std::vector<Scout> scouts,
                 std::unique_ptr<ChannelModel> channel, SessionSeeds seeds)
    : world_(spec),
      guide_(std::move(guide)),
      scouts_(std::move(scouts)),
      channel_(std::move(channel)),
      seeds_(seeds),
      received_(scouts_.size()),
      erased_(scouts_.size()),
      scout_steps_(scouts_.size()),
      actions_(static_cast<size_t>(spec.scouts)) {
  if (static_cast<int>(scouts_.size()) != spec.scouts)
    throw std::invalid_argument("Session: " + std::to_string(scouts_.size()) + " scouts for a world of " +
                                std::to_string(spec.scouts));
}

void Session::begin_episode(uint64_t episode) {
  result_ = EpisodeResult{};
  result_.episode = episode;
  reward_ = 0;
  world_.reset(episode_seed(seeds_.stream, seeds_.world, episode));
  guide_->begin_episode();
  for (auto& scout : scouts_) scout.begin_episode(episode);
  world_.observe(observation_);
}

void Session::transmit(const BitFrame* message) {
  const uint64_t t = static_cast<uint64_t>(world_.steps());
  const bool erasing = channel_->erases();
  message_sent_ = message != nullptr;
  const int v = message ? 1 : guide_->copies();
  const BitFrame* sent = message ? message : guide_->frames({observation_, reward_, world_.items_in_play()});
  result_.copies_sent += v;
  result_.max_copies = std::max(result_.max_copies, v);
  for (size_t i = 0; i < scouts_.size(); ++i) {
    const auto receiver = static_cast<uint32_t>(i + 1);  // scout ids start at 1; the guide is 0
    if (received_[i].size() < static_cast<size_t>(v)) received_[i].resize(static_cast<size_t>(v));  // to the largest V seen
    if (erasing && erased_[i].size() < static_cast<size_t>(v)) erased_[i].resize(static_cast<size_t>(v));
    ScoutStep& step = scout_steps_[i];
    step = ScoutStep{v, sent[0].size(), 0, false};
    NoiseKey key{seeds_.noise, episode().episode, t, receiver, 0};
    key.receiver_stream = key.receiver_hash();
    for (int c = 0; c < v; ++c) {
      BitFrame& copy = received_[i][static_cast<size_t>(c)];
      copy = sent[c];
      key.copy = static_cast<uint32_t>(c);
      step.bits_flipped += channel_->apply(key, copy, erasing ? &erased_[i][static_cast<size_t>(c)] : nullptr);
    }
    result_.bits_flipped += step.bits_flipped;
    if (message) continue;
    const ScoutCounters before = scouts_[i].counters();
    scouts_[i].receive(received_[i].data(), v, erasing ? erased_[i].data() : nullptr);
    result_.frames += scouts_[i].counters().frames - before.frames;
    step.check_failed = scouts_[i].counters().failures != before.failures;
    result_.check_failures += step.check_failed ? 1 : 0;
    result_.losses += scouts_[i].counters().losses - before.losses;
  }
  if (message) return;
  for (size_t i = 0; i < scouts_.size(); ++i) {
    const Feedback& f = scouts_[i].feedback();
    guide_->on_feedback(static_cast<int>(i), f);
    for (size_t j = 0; j < scouts_.size(); ++j)
      if (j != i) scouts_[j].on_peer_feedback(static_cast<int>(i), f);
  }
}

StepOutcome Session::advance(const Action* chosen) {
  for (size_t i = 0; i < scouts_.size(); ++i) {
    if (message_sent_) {
      actions_[i] = chosen ? chosen[i] : Action::Stay;
      continue;
    }
    const long held = scouts_[i].counters().holds;
    actions_[i] = chosen ? scouts_[i].decide(chosen[i]) : scouts_[i].decide();
    result_.holds += scouts_[i].counters().holds - held;
  }
  const StepOutcome out = world_.step(actions_);
  reward_ = out.reward;
  result_.team_return += out.reward;
  result_.steps = world_.steps();
  result_.play_digest = world_.play_digest();
  world_.observe(observation_);
  return out;
}

EpisodeResult Session::run_episode(uint64_t episode, int max_steps) {
  begin_episode(episode);
  for (int t = 0; t < max_steps; ++t) {
    transmit();
    if (advance().done) return result_;
  }
  result_.capped = true;
  return result_;
}

}  // namespace gs
