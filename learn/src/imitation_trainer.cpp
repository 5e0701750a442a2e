#include "gs/learn/imitation_trainer.h"

#include <ATen/Parallel.h>

#include <chrono>
#include <string>
#include <unordered_map>

#include "gs/base/grid_symmetry.h"
#include "gs/base/rng.h"
#include "gs/learn/imitation.h"
#include "gs/learn/noise_free_link.h"
#include "gs/plan/expert.h"
#include "gs/world/world.h"

namespace gs {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The stream of the coin that picks who acts in a step of rounds >= 1.
constexpr uint64_t kMixStream = 0x6D6978;  // "mix"

}  // namespace

struct ImitationTrainer::Impl {
  Impl(const WorldSpec& w, const TrainSpec& s, uint64_t sd)
      : spec(s), seed(sd), world(w), image(w), link(w), expert(w), states(w.field_count(), w.scouts, s.imitation.optimal_sets),
        mix(hash_combine(sd, kMixStream)) {
    at::set_num_threads(1);  // one core, and OpenBLAS's results stay the same (docs/TRAINING.md)
    // A joint run's one network takes the first scout's seed.
    const int networks = s.imitation.joint ? 1 : w.scouts;
    if (s.imitation.symmetries)
      for (const GridSymmetry& g : kGridSymmetries) {
        std::vector<int> to(static_cast<size_t>(joint_action_count(w.scouts)));
        std::vector<Action> joint(static_cast<size_t>(w.scouts));
        for (size_t j = 0; j < to.size(); ++j) {
          for (int i = 0; i < w.scouts; ++i) joint[static_cast<size_t>(i)] = g.map(joint_part(static_cast<int>(j), i));
          to[j] = joint_index(joint);
        }
        joint_images.push_back(std::move(to));
      }
    for (int i = 0; i < networks; ++i)
      learners.emplace_back(w.field_count(), s.imitation.joint ? joint_action_count(w.scouts) : kActionCount, s.dqn.hidden,
                            s.dqn.input_scale, s.imitation, hash_combine(seed, static_cast<uint64_t>(i + 1)));
  }

  // The expert's label of the world's state, and (optimal_sets) every optimal joint action.
  struct Label {
    std::vector<Action> joint;
    std::vector<int> optimal_set;  // joint indices; empty without optimal_sets
  };
  const Label& expert_label();
  Label label_of(const Placement& now);
  void add_images(const Label& label);
  int rollout(long episode, int round);
  double greedy_mean_steps();
  void greedy_actions(const Message& observation, std::vector<Action>& actions) const {
    if (!spec.imitation.joint) {
      for (size_t i = 0; i < learners.size(); ++i) actions[i] = learners[i].act(observation.fields);
      return;
    }
    const int joint = learners.front().best_output(observation.fields);
    for (size_t i = 0; i < actions.size(); ++i) actions[i] = joint_part(joint, static_cast<int>(i));
  }
  int label_column(size_t learner) const {
    return spec.imitation.joint ? ImitationLearner::kJoint : static_cast<int>(learner);
  }

  TrainSpec spec;
  uint64_t seed;
  World world;
  World image;  // symmetries: the world's state in another symmetry of the grid, to observe it
  NoiseFreeLink link;
  Expert expert;
  LabelledStates states;
  Rng mix;
  std::vector<ImitationLearner> learners;
  // DAgger revisits states often (every round starts from the same kinds of
  // placements): each is solved once.
  std::unordered_map<std::string, Label> labels;
  // symmetries: each joint action index's image under each grid symmetry.
  std::vector<std::vector<int>> joint_images;
  std::vector<ImitationRound> rounds;
};

ImitationTrainer::Impl::Label ImitationTrainer::Impl::label_of(const Placement& now) {
  if (spec.imitation.optimal_sets) {
    const auto set = expert.optimal_joint_actions(now);
    Label label{set.front(), {}};  // joint_action's label: the expert's walk (round 0, the mix) stays the same
    for (const auto& joint : set) label.optimal_set.push_back(joint_index(joint));
    return label;
  }
  const bool planned = spec.imitation.expert == ImitationExpert::Plan;
  return {planned ? expert.planned_action(now) : expert.joint_action(now), {}};
}

// The world's state seen in each other symmetry of the grid, observed as a scout
// would observe it, labelled with the image of its optimal set.
void ImitationTrainer::Impl::add_images(const Label& label) {
  const int grid = world.spec().grid;
  auto mapped = [grid](const GridSymmetry& g, std::vector<Cell> cells) {
    for (Cell& c : cells) c = g.map(c, grid);
    return cells;
  };
  Fields fields;
  std::vector<int> set;
  std::vector<Action> joint(label.joint.size());
  for (size_t g = 1; g < kGridSymmetries.size(); ++g) {
    const GridSymmetry& symmetry = kGridSymmetries[g];
    image.place(symmetry.map(world.guide(), grid), mapped(symmetry, world.scouts()), mapped(symmetry, world.items()));
    image.observe(fields);
    set.clear();
    for (int j : label.optimal_set) set.push_back(joint_images[g][static_cast<size_t>(j)]);
    for (size_t i = 0; i < joint.size(); ++i) joint[i] = symmetry.map(label.joint[i]);
    states.add(fields, joint, &set);
  }
}

const ImitationTrainer::Impl::Label& ImitationTrainer::Impl::expert_label() {
  const Placement now{world.guide(), world.scouts(), world.items()};
  std::string key;
  for (const auto* cells : {&now.scouts, &now.items})
    for (Cell c : *cells) key += {static_cast<char>(c.row), static_cast<char>(c.col)};
  key += {static_cast<char>(now.guide.row), static_cast<char>(now.guide.col), static_cast<char>(now.items.size())};
  const auto found = labels.find(key);
  if (found != labels.end()) return found->second;
  return labels.emplace(std::move(key), label_of(now)).first->second;
}

int ImitationTrainer::Impl::rollout(long episode, int round) {
  world.reset(episode_seed(SeedStream::Train, seed, static_cast<uint64_t>(episode)));
  Message observation;
  std::vector<Action> actions(static_cast<size_t>(states.scouts()));
  int reward = 0;
  for (int t = 0; t < spec.max_steps; ++t) {
    link.receive(world, reward, observation);
    const Label& label = expert_label();
    states.add(observation.fields, label.joint, spec.imitation.optimal_sets ? &label.optimal_set : nullptr);
    if (spec.imitation.symmetries) add_images(label);
    if (round == 0 || mix.uniform01() < spec.imitation.expert_mix) actions = label.joint;
    else greedy_actions(observation, actions);
    const StepOutcome out = world.step(actions);
    if (out.done) return t + 1;
    reward = out.reward;
  }
  return spec.max_steps;
}

double ImitationTrainer::Impl::greedy_mean_steps() {
  const long first = static_cast<long>(spec.imitation.rounds) * spec.imitation.episodes_per_round;
  long steps = 0;
  Message observation;
  std::vector<Action> actions(static_cast<size_t>(states.scouts()));
  for (long e = first; e < first + kCurveEpisodes; ++e) {
    world.reset(episode_seed(SeedStream::Train, seed, static_cast<uint64_t>(e)));
    int reward = 0, t = 0;
    for (bool done = false; !done && t < spec.max_steps; ++t) {
      link.receive(world, reward, observation);
      greedy_actions(observation, actions);
      const StepOutcome out = world.step(actions);
      done = out.done;
      reward = out.reward;
    }
    steps += t;
  }
  return static_cast<double>(steps) / kCurveEpisodes;
}

ImitationTrainer::ImitationTrainer(const WorldSpec& world, const TrainSpec& spec, uint64_t seed)
    : impl_(std::make_unique<Impl>(world, spec, seed)) {}
ImitationTrainer::~ImitationTrainer() = default;

void ImitationTrainer::run(const std::atomic<bool>& stop, const std::function<void(const ImitationProgress&)>& progress,
                           double progress_seconds) {
  Impl& m = *impl_;
  const ImitationParams& p = m.spec.imitation;
  const auto began = Clock::now();
  auto last_report = began;
  ImitationProgress report;
  auto tell = [&] {
    report.states = m.states.rows();
    report.seconds = seconds_since(began);
    report.last = m.rounds.empty() ? nullptr : &m.rounds.back();
    progress(report);
    last_report = Clock::now();
  };
  for (int round = static_cast<int>(m.rounds.size()); round < p.rounds && !stop.load(); ++round) {
    report = ImitationProgress{};
    report.round = round;
    report.phase = "rollout";
    const auto rollout_began = Clock::now();
    const long labelled_before = m.states.rows();
    for (long e = 0; e < p.episodes_per_round && !stop.load(); ++e) {
      m.rollout(static_cast<long>(round) * p.episodes_per_round + e, round);
      report.episodes = e + 1;
      if (seconds_since(last_report) >= progress_seconds) {
        report.labels_per_second = static_cast<double>(m.states.rows() - labelled_before) / seconds_since(rollout_began);
        tell();
      }
    }
    if (stop.load()) break;
    report.phase = "fit";
    tell();
    ImitationRound done;
    done.round = round;
    done.states = m.states.rows();
    for (size_t i = 0; i < m.learners.size() && !stop.load(); ++i) {
      m.learners[i].fit(m.states, m.label_column(i));
      done.accuracy.push_back(m.learners[i].accuracy(m.states, m.label_column(i)));
    }
    if (stop.load()) break;
    done.greedy_mean_steps = m.greedy_mean_steps();
    done.seconds = seconds_since(began);
    m.rounds.push_back(std::move(done));
    tell();
  }
}

const std::vector<ImitationRound>& ImitationTrainer::rounds() const { return impl_->rounds; }

long ImitationTrainer::episodes_done() const {
  return static_cast<long>(impl_->rounds.size()) * impl_->spec.imitation.episodes_per_round;
}

std::vector<QNetwork> ImitationTrainer::networks() const {
  std::vector<QNetwork> nets;
  if (!impl_->spec.imitation.joint) {
    for (const auto& l : impl_->learners) nets.push_back(l.network());
    return nets;
  }
  const QNetwork team = impl_->learners.front().network();
  const int scouts = impl_->states.scouts();
  for (int i = 0; i < scouts; ++i) nets.emplace_back(team.layers(), JointRole{scouts, i});
  return nets;
}

}  // namespace gs
