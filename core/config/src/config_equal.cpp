// Two configs that say the same: every field a file can set, compared one by one
// (where a config was read from, source and model_dir, is not what it says). What
// the config fuzzer and the YAML tests check a round trip against: to_yaml's text
// compared with itself cannot see a field to_yaml forgets to write.
#include <tuple>

#include "gs/config/config.h"

namespace gs {

namespace {

auto fields(const Rewards& r) { return std::tie(r.step, r.treat, r.remaining, r.collision, r.distance, r.done); }
auto fields(const AdaptiveCopiesParams& a) {
  return std::tie(a.start, a.step, a.cap, a.min_frames, a.threshold, a.lower_at, a.window, a.floor);
}
auto fields(const RecovererSpec& r) { return std::tie(r.enabled, r.history, r.valid_weight); }
auto fields(const CodedSpec& c) {
  return std::tie(c.cap, c.adapt, c.floor, c.window, c.interleave, c.tracking_frames, c.beam, c.deviation);
}
auto fields(const ChannelSpec& c) { return std::tie(c.model, c.p, c.burst, c.depth, c.period); }
auto fields(const SeedSpec& s) { return std::tie(s.train, s.eval, s.noise, s.learners); }
auto fields(const DqnParams& d) {
  return std::tie(d.hidden, d.lr, d.batch, d.gamma, d.tau, d.replay, d.grad_clip, d.input_scale, d.reward_scale);
}
auto fields(const ImitationParams& i) {
  return std::tie(i.rounds, i.episodes_per_round, i.epochs, i.batch, i.lr, i.expert_mix, i.expert, i.joint, i.optimal_sets,
                  i.symmetries);
}

bool same(const WorldSpec& a, const WorldSpec& b) {
  return std::tie(a.scenario, a.grid, a.scouts, a.items) == std::tie(b.scenario, b.grid, b.scouts, b.items) &&
         fields(a.rewards) == fields(b.rewards);
}

bool same(const LinkSpec& a, const LinkSpec& b) {
  // `copies:` holds either "adaptive" or the fixed count: a fixed count is not said of an adaptive link.
  return a.check == b.check && a.adaptive == b.adaptive && (a.adaptive || a.fixed_copies == b.fixed_copies) &&
         fields(a.adaptive_params) == fields(b.adaptive_params) && fields(a.recoverer) == fields(b.recoverer) &&
         fields(a.coded) == fields(b.coded);
}

bool same(const TrainChannel& a, const TrainChannel& b) {
  // A channel not trained through says nothing of its model.
  return a.enabled == b.enabled && (!a.enabled || (fields(a.channel) == fields(b.channel) && a.handling == b.handling));
}

bool same(const TrainSpec& a, const TrainSpec& b) {
  return std::tie(a.method, a.episodes, a.max_steps, a.epsilon_start, a.epsilon_end, a.epsilon_decay, a.threads) ==
             std::tie(b.method, b.episodes, b.max_steps, b.epsilon_start, b.epsilon_end, b.epsilon_decay, b.threads) &&
         fields(a.imitation) == fields(b.imitation) && fields(a.dqn) == fields(b.dqn) && same(a.channel, b.channel);
}

}  // namespace

bool says_the_same(const Config& a, const Config& b) {
  return same(a.world, b.world) && same(a.link, b.link) && fields(a.channel) == fields(b.channel) &&
         fields(a.seeds) == fields(b.seeds) && same(a.train, b.train);
}

}  // namespace gs
