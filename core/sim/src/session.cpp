#include "gs/sim/session.h"

#include <algorithm>
#include <stdexcept>

#include "gs/link/vote.h"

namespace gs {

Session::Session(const WorldSpec& spec, std::unique_ptr<Guide> guide, std::vector<Scout> scouts,
                 std::unique_ptr<ChannelModel> channel, SessionSeeds seeds)
    : world_(spec),
      guide_(std::move(guide)),
      scouts_(std::move(scouts)),
      channel_(std::move(channel)),
      seeds_(seeds),
      copies_(kMaxCopies),
      erased_(kMaxCopies),
      actions_(static_cast<size_t>(spec.scouts)) {
  if (static_cast<int>(scouts_.size()) != spec.scouts)
    throw std::invalid_argument("Session: " + std::to_string(scouts_.size()) + " scouts for a world of " +
                                std::to_string(spec.scouts));
}

EpisodeResult Session::run_episode(uint64_t episode, int max_steps) {
  EpisodeResult result;
  result.episode = episode;
  world_.reset(episode_seed(seeds_.stream, seeds_.world, episode));
  guide_->begin_episode();
  for (auto& scout : scouts_) scout.begin_episode(episode);
  int reward = 0;
  for (int t = 0; t < max_steps; ++t) {
    world_.observe(observation_);
    const int v = guide_->copies();
    const bool erasing = channel_->erases();
    const BitFrame* sent = guide_->frames({observation_, reward, world_.items_in_play()});
    result.copies_sent += v;
    result.max_copies = std::max(result.max_copies, v);
    for (size_t i = 0; i < scouts_.size(); ++i) {
      const auto receiver = static_cast<uint32_t>(i + 1);  // scout ids start at 1; the guide is 0
      for (int c = 0; c < v; ++c) {
        copies_[static_cast<size_t>(c)] = sent[c];
        result.bits_flipped += channel_->apply(
            {seeds_.noise, episode, static_cast<uint64_t>(t), receiver, static_cast<uint32_t>(c)},
            copies_[static_cast<size_t>(c)], erasing ? &erased_[static_cast<size_t>(c)] : nullptr);
      }
      const ScoutCounters before = scouts_[i].counters();
      scouts_[i].receive(copies_.data(), v, erasing ? erased_.data() : nullptr);
      result.frames += scouts_[i].counters().frames - before.frames;
      result.check_failures += scouts_[i].counters().failures - before.failures;
      result.losses += scouts_[i].counters().losses - before.losses;
    }
    // Broadcast feedback: a new V takes effect from the next frame; a lock, from
    // this step's decisions (every scout decides after every broadcast).
    for (size_t i = 0; i < scouts_.size(); ++i) {
      const Feedback& f = scouts_[i].feedback();
      guide_->on_feedback(static_cast<int>(i), f);
      for (size_t j = 0; j < scouts_.size(); ++j)
        if (j != i) scouts_[j].on_peer_feedback(static_cast<int>(i), f);
    }
    for (size_t i = 0; i < scouts_.size(); ++i) {
      const long held = scouts_[i].counters().holds;
      actions_[i] = scouts_[i].decide();
      result.holds += scouts_[i].counters().holds - held;
    }
    const StepOutcome out = world_.step(actions_);
    reward = out.reward;
    result.team_return += out.reward;
    result.steps = t + 1;
    result.play_digest = world_.play_digest();
    if (out.done) return result;
  }
  result.capped = true;
  return result;
}

}  // namespace gs
