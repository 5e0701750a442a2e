#include "gs/sim/vector_session.h"

#include <algorithm>
#include <stdexcept>

#include "gs/config/config.h"

namespace gs {

int mode_max_copies(EvalMode mode, const LinkSpec& link) {
  switch (mode) {
    case EvalMode::Norm:
    case EvalMode::Noised: return 1;
    case EvalMode::Belief: return link.coded.cap;
    default: return link.adaptive ? link.adaptive_params.cap : link.fixed_copies;
  }
}

struct VectorSession::Env {
  ModeSession run;
  uint64_t next_episode = 0;  // the next of this world's episodes: i, i + N, ...
  bool finished = false;
  std::vector<Action> actions;
  BitFrame message;
};

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// One bit per byte, most significant first, a word at a time.
void unpack(const BitFrame& frame, uint8_t* out) {
  for (int w = 0; w < frame.word_count(); ++w) {
    const uint64_t word = frame.word(w);
    const int bits = std::min(64, frame.size() - 64 * w);
    for (int b = 0; b < bits; ++b) out[64 * w + b] = static_cast<uint8_t>((word >> (63 - b)) & 1U);
  }
}

}  // namespace

VectorSession::VectorSession(const WorldSpec& world, const LinkSpec& link,
                             std::vector<std::shared_ptr<const QNetwork>> nets, const VectorSpec& spec)
    : world_(world), link_(link), nets_(std::move(nets)), spec_(spec), pool_(std::max(1, spec.threads)) {
  require(spec.envs >= 1, "num_envs: " + std::to_string(spec.envs) + " (must be at least 1)");
  require(spec.threads >= 1, "threads: " + std::to_string(spec.threads) + " (must be at least 1)");
  require(spec.max_steps >= 1, "max_steps: " + std::to_string(spec.max_steps) + " (must be at least 1)");
  require(spec.p >= 0 && spec.p <= 0.5, "p: " + std::to_string(spec.p) + " (must be in [0, 0.5])");
  require(!spec.own_messages || spec.observation == ObservationKind::Bits,
          "obs: the caller's own messages are observed as bits (obs='bits'); no receiver of ours can decode them");
  require(nets_.empty() || static_cast<int>(nets_.size()) == world.scouts,
          "model: " + std::to_string(nets_.size()) + " networks for " + std::to_string(world.scouts) + " scouts");
  max_copies_ = mode_max_copies(spec.mode, link);
  frame_bits_ = link_for_mode(spec.mode, world, link, spec.p).frame_bits();
  const size_t n = static_cast<size_t>(spec.envs), m = static_cast<size_t>(world.scouts);
  observations_.assign(n * m * static_cast<size_t>(observation_size()), 0);
  held_.assign(n * m, 0);
  check_failed_.assign(n * m, 0);
  bits_flipped_.assign(n * m, 0);
  for (auto* v : {&terminated_, &truncated_}) v->assign(n, 0);
  for (auto* v : {&copies_, &channel_bits_, &steps_, &guide_rewards_, &final_steps_}) v->assign(n, 0);
  rewards_.assign(n, 0);
  episodes_.assign(n, 0);
  final_returns_.assign(n, 0);
  final_digests_.assign(n, 0);
  states_.assign(n * static_cast<size_t>(fields()), 0);
  reset(spec.seed);
}

VectorSession::~VectorSession() = default;

int VectorSession::observation_size() const {
  if (spec_.observation == ObservationKind::Decoded) return fields();
  return spec_.own_messages ? message_bits() : max_copies_ * frame_bits_;
}

int VectorSession::message_bits() const { return paper_budget_bits(world_); }

void VectorSession::reset(uint64_t seed) {
  spec_.seed = seed;
  worlds_.clear();
  for (int i = 0; i < spec_.envs; ++i) {
    auto env = std::make_unique<Env>();
    env->run = make_mode_session(spec_.mode, spec_.p, world_, link_, nets_, spec_.channel,
                                 SessionSeeds{seed, spec_.stream, spec_.noise_seed}, spec_.escape_loops);
    env->next_episode = static_cast<uint64_t>(i);
    env->actions.resize(static_cast<size_t>(world_.scouts));
    worlds_.push_back(std::move(env));
  }
  pool_.run(spec_.envs, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) begin_env(i, worlds_[static_cast<size_t>(i)]->next_episode);
  });
}

void VectorSession::begin(int env, uint64_t episode) {
  require(env >= 0 && env < spec_.envs, "env: " + std::to_string(env) + " (there are " + std::to_string(spec_.envs) + ")");
  begin_env(env, episode);
}

void VectorSession::begin_env(int i, uint64_t episode) {
  Env& env = *worlds_[static_cast<size_t>(i)];
  Session& session = *env.run.session;
  session.begin_episode(episode);
  env.next_episode = episode + static_cast<uint64_t>(spec_.envs);
  env.finished = false;
  episodes_[static_cast<size_t>(i)] = static_cast<int64_t>(episode);
  steps_[static_cast<size_t>(i)] = 0;
  guide_rewards_[static_cast<size_t>(i)] = 0;
  std::copy(session.state().begin(), session.state().end(), states_.begin() + static_cast<long>(i) * fields());
  if (!spec_.own_messages) transmit_env(i, nullptr);
}

void VectorSession::step(const uint8_t* actions) {
  const int m = world_.scouts;
  if (actions) {
    for (int k = 0; k < spec_.envs * m; ++k)
      if (actions[k] >= kActionCount)
        throw std::invalid_argument("actions[" + std::to_string(k / m) + "][" + std::to_string(k % m) + "] = " +
                                    std::to_string(actions[k]) + ": not an action (0..4: up, left, right, down, stay)");
  } else {
    require(!nets_.empty() || spec_.mode == EvalMode::Random,
            "actions: none given, and the scouts have no model to act by (load one, or pass actions)");
    require(!spec_.own_messages, "actions: the scouts cannot act by their model on the caller's own messages");
  }
  for (int i = 0; i < spec_.envs; ++i)
    if (worlds_[static_cast<size_t>(i)]->finished)
      throw std::logic_error("env " + std::to_string(i) + ": its episode has ended; reset it before stepping again");
  pool_.run(spec_.envs, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) step_env(i, actions ? actions + static_cast<long>(i) * m : nullptr);
  });
}

void VectorSession::step_env(int i, const uint8_t* actions) {
  Env& env = *worlds_[static_cast<size_t>(i)];
  Session& session = *env.run.session;
  const size_t n = static_cast<size_t>(i);
  if (actions)
    for (size_t j = 0; j < env.actions.size(); ++j) env.actions[j] = action_from_index(actions[j]);
  const StepOutcome out = session.advance(actions ? env.actions.data() : nullptr);
  const EpisodeResult& result = session.episode();
  rewards_[n] = static_cast<float>(out.reward);
  steps_[n] = result.steps;
  terminated_[n] = out.done ? 1 : 0;
  truncated_[n] = !out.done && result.steps >= spec_.max_steps ? 1 : 0;
  if (terminated_[n] || truncated_[n]) {
    final_steps_[n] = result.steps;
    final_returns_[n] = result.team_return;
    final_digests_[n] = result.play_digest;
    if (spec_.autoreset) begin_env(i, env.next_episode);
    else env.finished = true;
    return;
  }
  guide_rewards_[n] = out.reward;
  std::copy(session.state().begin(), session.state().end(), states_.begin() + static_cast<long>(i) * fields());
  if (!spec_.own_messages) transmit_env(i, nullptr);
}

void VectorSession::transmit_messages(const uint8_t* bits, const int32_t* lengths) {
  require(spec_.own_messages, "messages: this env sends the guide's frames (make it with message=...)");
  const int most = message_bits();
  for (int i = 0; i < spec_.envs; ++i)
    if (lengths[i] < 1 || lengths[i] > most)
      throw std::invalid_argument("message of env " + std::to_string(i) + ": " + std::to_string(lengths[i]) +
                                  " bits (must be 1.." + std::to_string(most) + ", the paper's budget)");
  for (long k = 0; k < static_cast<long>(spec_.envs) * most; ++k)
    if (bits[k] > 1)
      throw std::invalid_argument("message of env " + std::to_string(k / most) + ": bit " + std::to_string(k % most) +
                                  " is " + std::to_string(bits[k]) + " (bits are 0 or 1)");
  pool_.run(spec_.envs, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      BitFrame& message = worlds_[static_cast<size_t>(i)]->message;
      message.clear();
      const uint8_t* row = bits + static_cast<long>(i) * most;
      for (int b = 0; b < lengths[i]; ++b) message.append(row[b], 1);
      transmit_env(i, &message);
    }
  });
}

void VectorSession::transmit_env(int i, const BitFrame* message) {
  Session& session = *worlds_[static_cast<size_t>(i)]->run.session;
  session.transmit(message);
  const size_t n = static_cast<size_t>(i);
  const int m = world_.scouts, size = observation_size();
  for (int j = 0; j < m; ++j) {
    const size_t k = n * static_cast<size_t>(m) + static_cast<size_t>(j);
    const ScoutStep& st = session.scout_step(j);
    copies_[n] = st.copies;
    channel_bits_[n] = st.copies * st.frame_bits;
    bits_flipped_[k] = static_cast<int32_t>(st.bits_flipped);
    check_failed_[k] = st.check_failed ? 1 : 0;
    const Fields* seen = message ? nullptr : session.scout_observation(j);
    held_[k] = !message && !seen ? 1 : 0;
    uint8_t* out = observations_.data() + k * static_cast<size_t>(size);
    std::fill(out, out + size, 0);
    if (spec_.observation == ObservationKind::Decoded) {
      if (seen) std::copy(seen->begin(), seen->end(), out);
      continue;
    }
    const BitFrame* received = session.received(j);
    for (int c = 0, at = 0; c < st.copies && at + st.frame_bits <= size; ++c, at += st.frame_bits) unpack(received[c], out + at);
  }
}

const World& VectorSession::world(int env) const {
  require(env >= 0 && env < spec_.envs, "env: " + std::to_string(env) + " (there are " + std::to_string(spec_.envs) + ")");
  return worlds_[static_cast<size_t>(env)]->run.session->world();
}

}  // namespace gs
