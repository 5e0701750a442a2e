#include "gs/learn/trainer.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "gs/base/rng.h"
#include "gs/learn/noise_free_link.h"
#include "gs/learn/step_pool.h"
#include "gs/sim/evaluation.h"
#include "gs/world/world.h"

namespace gs {

namespace {

// Each learner runs on its own thread; ATen's intra-op threads would only fight
// over the two cores (torch-facts.md). The setting is per thread with OpenMP.
void single_threaded_aten() { at::set_num_threads(1); }

}  // namespace

struct Trainer::Impl {
  Impl(const WorldSpec& w, const TrainSpec& s, const SeedSpec& seeds, const LinkSpec& link_spec)
      : spec(s),
        seed(seeds.train),
        world(w),
        link(w),
        pool(std::max(1, std::min(s.threads, w.scouts)), single_threaded_aten) {
    single_threaded_aten();
    for (int i = 0; i < w.scouts; ++i)
      learners.emplace_back(w.field_count(), kActionCount, s.dqn, dqn_learner_seed(seeds, i));
    if (s.channel.enabled) {
      // gs-eval's pipeline on the training stream's worlds; no networks, so the
      // learners choose every action (no loop escape: nothing greedy acts).
      channel = make_mode_session(channel_handling_mode(s.channel.handling), s.channel.channel.p, w, link_spec, {},
                                  s.channel.channel, SessionSeeds{seed, SeedStream::Train, train_noise_seed(seeds.noise)},
                                  false);
      received_now.resize(static_cast<size_t>(w.scouts));
      received_next.resize(static_cast<size_t>(w.scouts));
    }
  }

  void receive(int reward, Message& out) { link.receive(world, reward, out); }
  // Every scout's decoded observation and reward of the frame just transmitted.
  void receive_channel(std::vector<Message>& out);

  int run_episode(long episode);
  int run_channel_episode(long episode);

  TrainSpec spec;
  uint64_t seed;
  World world;
  NoiseFreeLink link;
  StepPool pool;
  std::vector<DqnLearner> learners;
  std::vector<int> steps;  // per finished episode
  ModeSession channel;     // training through the channel: the pipeline (else empty)
  std::vector<Message> received_now, received_next;  // per scout
  TransitionObserver observer;
};

void Trainer::Impl::receive_channel(std::vector<Message>& out) {
  Session& s = *channel.session;
  for (size_t i = 0; i < out.size(); ++i) {
    const Fields* seen = s.scout_observation(static_cast<int>(i));
    // The paper's receivers never hold a scout still (only belief's lock does).
    if (!seen) throw std::logic_error("training through the channel: scout " + std::to_string(i + 1) + " holds still");
    out[i].fields = *seen;
    out[i].reward = s.scout_reward(static_cast<int>(i));
  }
}

// The same step as run_episode's, through the pipeline: transmit() carries the
// state's frame (and the last reward) over the channel into every scout's receiver;
// each learner acts on its own scout's decoded observation; advance() steps the
// world; transmit() again delivers o_{t+1} and r_{t+1} as each scout receives them
// (after the last step too: the terminal frame, which an evaluation never sends,
// carries the episode's last reward).
int Trainer::Impl::run_channel_episode(long episode) {
  const double epsilon = epsilon_for(episode, spec.epsilon_start, spec.epsilon_end, spec.epsilon_decay);
  Session& s = *channel.session;
  s.begin_episode(static_cast<uint64_t>(episode));
  s.transmit();
  receive_channel(received_now);
  std::vector<Action> actions(learners.size());
  for (int t = 0; t < spec.max_steps; ++t) {
    for (size_t i = 0; i < learners.size(); ++i) actions[i] = learners[i].act(received_now[i].fields, epsilon);
    const StepOutcome out = s.advance(actions.data());
    s.transmit();
    receive_channel(received_next);
    if (observer)
      for (size_t i = 0; i < learners.size(); ++i)
        observer(static_cast<int>(i), s.state(), received_now[i], actions[i], received_next[i], out);
    pool.run(static_cast<int>(learners.size()), [&](int i) {
      const auto k = static_cast<size_t>(i);
      auto& l = learners[k];
      l.remember(received_now[k].fields, actions[k], static_cast<float>(received_next[k].reward),
                 received_next[k].fields, out.done);
      l.optimize();
    });
    std::swap(received_now, received_next);
    if (out.done) return t + 1;
  }
  return spec.max_steps;
}

int Trainer::Impl::run_episode(long episode) {
  const double epsilon = epsilon_for(episode, spec.epsilon_start, spec.epsilon_end, spec.epsilon_decay);
  world.reset(episode_seed(SeedStream::Train, seed, static_cast<uint64_t>(episode)));
  Message now, next;
  receive(0, now);
  std::vector<Action> actions(learners.size());
  for (int t = 0; t < spec.max_steps; ++t) {
    for (size_t i = 0; i < learners.size(); ++i) actions[i] = learners[i].act(now.fields, epsilon);
    const StepOutcome out = world.step(actions);
    receive(out.reward, next);
    // Every learner stores (o_t, a_t, r_{t+1}, o_{t+1}) and takes one optimisation
    // step; they are independent, so they run in parallel.
    pool.run(static_cast<int>(learners.size()), [&](int i) {
      auto& l = learners[static_cast<size_t>(i)];
      l.remember(now.fields, actions[static_cast<size_t>(i)], static_cast<float>(next.reward), next.fields, out.done);
      l.optimize();
    });
    std::swap(now, next);
    if (out.done) return t + 1;
  }
  return spec.max_steps;
}

Trainer::Trainer(const WorldSpec& world, const TrainSpec& spec, const SeedSpec& seeds, const LinkSpec& link)
    : impl_(std::make_unique<Impl>(world, spec, seeds, link)) {}
Trainer::~Trainer() = default;

void Trainer::run(const std::atomic<bool>& stop, const std::function<void(const TrainProgress&)>& progress,
                  double progress_seconds) {
  using clock = std::chrono::steady_clock;
  Impl& m = *impl_;
  const auto start = clock::now();
  auto last_report = start;
  long env_steps = 0;
  auto report = [&] {
    TrainProgress p;
    p.episode = static_cast<long>(m.steps.size());
    const size_t window = std::min<size_t>(1000, m.steps.size());
    long sum = 0;
    for (size_t i = m.steps.size() - window; i < m.steps.size(); ++i) sum += m.steps[i];
    p.mean_steps = window ? static_cast<double>(sum) / static_cast<double>(window) : 0;
    p.epsilon = epsilon_for(p.episode, m.spec.epsilon_start, m.spec.epsilon_end, m.spec.epsilon_decay);
    const double seconds = std::chrono::duration<double>(clock::now() - start).count();
    p.env_steps = env_steps;
    p.steps_per_second = seconds > 0 ? static_cast<double>(env_steps) / seconds : 0;
    progress(p);
  };
  while (static_cast<long>(m.steps.size()) < m.spec.episodes && !stop.load()) {
    const long e = static_cast<long>(m.steps.size());
    const int n = m.spec.channel.enabled ? m.run_channel_episode(e) : m.run_episode(e);
    m.steps.push_back(n);
    env_steps += n;
    if (std::chrono::duration<double>(clock::now() - last_report).count() >= progress_seconds) {
      last_report = clock::now();
      report();
    }
  }
  report();
}

long Trainer::episodes_done() const { return static_cast<long>(impl_->steps.size()); }
const std::vector<int>& Trainer::episode_steps() const { return impl_->steps; }

std::vector<QNetwork> Trainer::networks() const {
  std::vector<QNetwork> nets;
  for (const auto& l : impl_->learners) nets.push_back(l.network());
  return nets;
}

void Trainer::observe_transitions(TransitionObserver observer) { impl_->observer = std::move(observer); }

void Trainer::save_checkpoint(const std::string& path) const {
  if (impl_->spec.channel.enabled)
    throw std::logic_error("a run through the channel has no checkpoint (its copy counts V carry across episodes)");
  TensorFile file;
  for (size_t i = 0; i < impl_->learners.size(); ++i)
    impl_->learners[i].save(file, "scout" + std::to_string(i + 1) + "/");
  const auto& steps = impl_->steps;
  file.tensors["episode_steps"] = {{static_cast<int64_t>(steps.size())}, std::vector<float>(steps.begin(), steps.end())};
  file.metadata["format"] = "guidescout-checkpoint-1";
  file.metadata["seed"] = std::to_string(impl_->seed);
  write_tensor_file(path, file);
}

void Trainer::load_checkpoint(const std::string& path) {
  if (impl_->spec.channel.enabled)
    throw std::logic_error("a run through the channel has no checkpoint (its copy counts V carry across episodes)");
  const TensorFile file = read_tensor_file(path);
  const auto format = file.metadata.find("format");
  if (format == file.metadata.end() || format->second != "guidescout-checkpoint-1")
    throw std::runtime_error(path + ": not a guidescout checkpoint");
  if (file.metadata.at("seed") != std::to_string(impl_->seed))
    throw std::runtime_error(path + ": checkpoint was made with seed " + file.metadata.at("seed") +
                             ", this run has seed " + std::to_string(impl_->seed));
  try {
    for (size_t i = 0; i < impl_->learners.size(); ++i)
      impl_->learners[i].load(file, "scout" + std::to_string(i + 1) + "/");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const auto it = file.tensors.find("episode_steps");
  if (it == file.tensors.end()) throw std::runtime_error(path + ": checkpoint lacks episode_steps");
  impl_->steps.assign(it->second.data.begin(), it->second.data.end());
}

}  // namespace gs
