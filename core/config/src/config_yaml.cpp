// to_yaml: a Config written back as the YAML that config.cpp reads. Every key is
// written, even at its default, so the file says all a run used; a key added to
// the loader must be added here too (config_yaml_test compares every field).
#include <charconv>
#include <locale>
#include <sstream>
#include <string>

#include "gs/config/config.h"

namespace gs {

namespace {

// The shortest text that reads back as the same double (std::to_chars' promise).
std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string list(const std::vector<int>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + std::to_string(values[i]);
  return out + "]";
}

void write_world(std::ostream& out, const WorldSpec& world) {
  const Rewards& r = world.rewards;
  out << "# The world: its scenario, size and reward constants.\n"
      << "scenario: " << scenario_name(world.scenario) << "\n"
      << "grid: " << world.grid << "\n"
      << "scouts: " << world.scouts << "\n"
      << "items: " << world.items << "\n"
      << "rewards:\n"
      << "  step: " << r.step << "\n"
      << "  treat: " << r.treat << "\n"
      << "  remaining: " << r.remaining << "\n"
      << "  collision: " << r.collision << "\n"
      << "  distance: " << number(r.distance) << "\n"
      << "  done: " << r.done << "\n";
}

void write_link(std::ostream& out, const LinkSpec& link) {
  const AdaptiveCopiesParams& a = link.adaptive_params;
  out << "\n# The link: the frame's check, the copies V of each frame, the message recoverer.\n"
      << "link:\n"
      << "  check: " << check_name(link.check) << "\n"
      << "  copies: " << (link.adaptive ? std::string("adaptive") : std::to_string(link.fixed_copies)) << "\n"
      << "  adaptive:\n"
      << "    start: " << a.start << "\n"
      << "    step: " << a.step << "\n"
      << "    cap: " << a.cap << "\n"
      << "    min_frames: " << a.min_frames << "\n"
      << "    threshold: " << number(a.threshold) << "\n"
      << "    lower_at: " << number(a.lower_at) << "\n"
      << "    window: " << a.window << "\n"
      << "    floor: " << a.floor << "\n"
      << "  recoverer:\n"
      << "    enabled: " << (link.recoverer.enabled ? "true" : "false") << "\n"
      << "    history: " << link.recoverer.history << "\n"
      << "    valid_weight: " << link.recoverer.valid_weight << "\n"
      << "  coded:  # mode belief: V blocks of the paper's frame size\n"
      << "    cap: " << link.coded.cap << "\n"
      << "    adapt: " << (link.coded.adapt ? "true" : "false") << "\n"
      << "    floor: " << link.coded.floor << "\n"
      << "    window: " << link.coded.window << "\n"
      << "    interleave: " << (link.coded.interleave ? "true" : "false") << "\n"
      << "    tracking_frames: " << (link.coded.tracking_frames ? "true" : "false") << "\n"
      << "    beam: " << link.coded.beam << "\n"
      << "    deviation: " << number(link.coded.deviation) << "\n";
}

// Each channel model writes its own keys.
void write_channel(std::ostream& out, const ChannelSpec& channel) {
  out << "\n# The channel the link runs over (bsc, gilbert_elliott or fading; p: the mean flip rate).\n"
      << "channel:\n"
      << "  model: " << channel.model << "\n"
      << "  p: " << number(channel.p) << "\n";
  if (channel.model == "gilbert_elliott") out << "  burst: " << number(channel.burst) << "\n";
  if (channel.model == "fading")
    out << "  depth: " << number(channel.depth) << "\n"
        << "  period: " << channel.period << "\n";
}

void write_seeds(std::ostream& out, const SeedSpec& seeds) {
  out << "\n# Seeds of the training episodes, the evaluation episodes and the channel's noise.\n"
      << "seeds:\n"
      << "  train: " << seeds.train << "\n"
      << "  eval: " << seeds.eval << "\n"
      << "  noise: " << seeds.noise << "\n";
  out << "  learners: " << learner_seeds_name(seeds.learners)
      << "  # one_way: each DQN learner's seed, one way from train (a scout process may be given it)\n";
}

void write_train(std::ostream& out, const TrainSpec& train) {
  const DqnParams& dqn = train.dqn;
  const ImitationParams& imitation = train.imitation;
  out << "\n# Training: the method (dqn | imitation); the DQN learner's episodes, network, optimiser and\n"
      << "# epsilon-greedy schedule; imitation's DAgger rounds and expert (exact | plan: big teams; it uses\n"
      << "# hidden, input_scale and max_steps too).\n"
      << "train:\n"
      << "  method: " << train_method_name(train.method) << "\n"
      << "  imitation:\n"
      << "    rounds: " << imitation.rounds << "\n"
      << "    episodes_per_round: " << imitation.episodes_per_round << "\n"
      << "    epochs: " << imitation.epochs << "\n"
      << "    batch: " << imitation.batch << "\n"
      << "    lr: " << number(imitation.lr) << "\n"
      << "    expert_mix: " << number(imitation.expert_mix) << "\n"
      << "    expert: " << imitation_expert_name(imitation.expert) << "\n"
      << "    joint: " << (imitation.joint ? "true" : "false") << "  # one network for the team's joint action\n"
      << "    optimal_sets: " << (imitation.optimal_sets ? "true" : "false")
      << "  # joint: fitted to every optimal joint action, not one\n"
      << "    symmetries: " << (imitation.symmetries ? "true" : "false")
      << "  # optimal_sets: also each state's 7 rotated and mirrored images\n"
      << "  episodes: " << train.episodes << "\n"
      << "  max_steps: " << train.max_steps << "\n"
      << "  threads: " << train.threads << "\n"
      << "  hidden: " << list(dqn.hidden) << "\n"
      << "  lr: " << number(dqn.lr) << "\n"
      << "  batch: " << dqn.batch << "\n"
      << "  gamma: " << number(dqn.gamma) << "\n"
      << "  tau: " << number(dqn.tau) << "\n"
      << "  replay: " << dqn.replay << "\n"
      << "  grad_clip: " << number(dqn.grad_clip) << "\n"
      << "  input_scale: " << number(dqn.input_scale) << "\n"
      << "  reward_scale: " << number(dqn.reward_scale) << "\n"
      << "  epsilon:\n"
      << "    start: " << number(train.epsilon_start) << "\n"
      << "    end: " << number(train.epsilon_end) << "\n"
      << "    decay: " << number(train.epsilon_decay) << "\n";
  // Absent means the noise-free link, so a noise-free run's file says nothing of it.
  if (!train.channel.enabled) return;
  const ChannelSpec& c = train.channel.channel;
  out << "  channel:  # the scouts learn through it: each from what its receiver decoded\n"
      << "    model: " << c.model << "\n"
      << "    p: " << number(c.p) << "\n";
  if (c.model == "gilbert_elliott") out << "    burst: " << number(c.burst) << "\n";
  if (c.model == "fading")
    out << "    depth: " << number(c.depth) << "\n"
        << "    period: " << c.period << "\n";
  out << "    handling: " << channel_handling_name(train.channel.handling) << "  # crc | none\n";
}

}  // namespace

std::string to_yaml(const Config& config) {
  std::ostringstream out;
  out.imbue(std::locale::classic());  // integers with no grouping whatever the global locale; doubles use number()
  write_world(out, config.world);
  write_link(out, config.link);
  write_channel(out, config.channel);
  write_seeds(out, config.seeds);
  write_train(out, config.train);
  return out.str();
}

}  // namespace gs
