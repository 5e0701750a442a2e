#include "gs/learn/imitation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>

#include "gs/learn/imitation_trainer.h"
#include "gs/learn/noise_free_link.h"
#include "gs/plan/expert.h"
#include "gs/world/world.h"

namespace gs {
namespace {

// The expert's labels on the first state of `episodes` FindingTreat 5x5 episodes.
LabelledStates expert_labelled(int episodes) {
  const WorldSpec spec = WorldSpec::finding_treat();
  World world(spec);
  NoiseFreeLink link(spec);
  Expert expert(spec);
  LabelledStates states(spec.field_count(), spec.scouts);
  Message observation;
  for (int e = 0; e < episodes; ++e) {
    world.reset(episode_seed(SeedStream::Train, 3, static_cast<uint64_t>(e)));
    link.receive(world, 0, observation);
    states.add(observation.fields, expert.joint_action({world.guide(), world.scouts(), world.items()}));
  }
  return states;
}

ImitationParams small_fit(int epochs, int batch) {
  ImitationParams p;
  p.epochs = epochs;
  p.batch = batch;
  p.lr = 3e-3;
  return p;
}

TEST(ImitationLearner, FitsASmallLabelledSetExactly) {
  const LabelledStates states = expert_labelled(64);
  for (int scout = 0; scout < 2; ++scout) {
    ImitationLearner learner(states.inputs(), kActionCount, {64, 64}, 0.25, small_fit(600, 16), 5);
    learner.fit(states, scout);
    EXPECT_EQ(learner.accuracy(states, scout), 1.0) << "scout " << scout + 1;
  }
}

TEST(ImitationLearner, TheDeployedNetworkTakesRawCoordinatesAndAgrees) {
  const LabelledStates states = expert_labelled(32);
  ImitationLearner learner(states.inputs(), kActionCount, {32}, 0.25, small_fit(50, 8), 9);
  learner.fit(states, 0);
  const QNetwork net = learner.network();
  for (long row = 0; row < states.rows(); ++row) {
    const auto first = states.fields().begin() + row * states.inputs();
    const Fields observation(first, first + states.inputs());
    EXPECT_EQ(net.greedy(observation), learner.act(observation));
  }
}

TEST(ImitationLearner, IsDeterministicBySeed) {
  const LabelledStates states = expert_labelled(32);
  ImitationLearner a(states.inputs(), kActionCount, {32}, 0.25, small_fit(20, 8), 4);
  ImitationLearner b(states.inputs(), kActionCount, {32}, 0.25, small_fit(20, 8), 4);
  a.fit(states, 1);
  b.fit(states, 1);
  EXPECT_EQ(a.network().to_tensors().tensors.at("0.weight").data, b.network().to_tensors().tensors.at("0.weight").data);
}

// One network for the team: its labels are the joint action (scout 1's the lowest
// digit), and each scout's deployed copy acts on its digit of the argmax.
TEST(ImitationLearner, AJointNetworkFitsTheTeamsActionAndEachScoutTakesItsDigit) {
  const LabelledStates states = expert_labelled(64);
  ImitationLearner learner(states.inputs(), joint_action_count(2), {64, 64}, 0.25, small_fit(600, 16), 5);
  learner.fit(states, ImitationLearner::kJoint);
  EXPECT_EQ(learner.accuracy(states, ImitationLearner::kJoint), 1.0);
  const QNetwork team = learner.network();
  const QNetwork scout1(team.layers(), JointRole{2, 0}), scout2(team.layers(), JointRole{2, 1});
  for (long row = 0; row < states.rows(); ++row) {
    const auto first = states.fields().begin() + row * states.inputs();
    const Fields observation(first, first + states.inputs());
    const int64_t* label = states.labels().data() + row * 2;
    EXPECT_EQ(learner.best_output(observation), label[0] + kActionCount * label[1]);
    EXPECT_EQ(action_index(scout1.greedy(observation)), label[0]);
    EXPECT_EQ(action_index(scout2.greedy(observation)), label[1]);
  }
}

// The expert's optimal sets on the first state of `episodes` FindingTreat 5x5 episodes.
LabelledStates expert_sets(int episodes) {
  const WorldSpec spec = WorldSpec::finding_treat();
  World world(spec);
  NoiseFreeLink link(spec);
  Expert expert(spec);
  LabelledStates states(spec.field_count(), spec.scouts, true);
  Message observation;
  for (int e = 0; e < episodes; ++e) {
    world.reset(episode_seed(SeedStream::Train, 3, static_cast<uint64_t>(e)));
    link.receive(world, 0, observation);
    const auto set = expert.optimal_joint_actions({world.guide(), world.scouts(), world.items()});
    std::vector<int> indices;
    for (const auto& joint : set) indices.push_back(joint_index(joint));
    states.add(observation.fields, set.front(), &indices);
  }
  return states;
}

TEST(LabelledStates, KeepsEachRowsOptimalSetAsBits) {
  LabelledStates states(2, 3, true);  // 125 joint actions: two 64-bit words a row
  const std::vector<int> first{0, 63, 64, 124}, second{7};
  states.add({1, 2}, {Action::Up, Action::Up, Action::Up}, &first);
  states.add({3, 4}, {Action::Down, Action::Up, Action::Up}, &second);
  ASSERT_TRUE(states.has_optimal_sets());
  for (int j = 0; j < 125; ++j) {
    EXPECT_EQ(states.in_optimal_set(0, j), j == 0 || j == 63 || j == 64 || j == 124) << j;
    EXPECT_EQ(states.in_optimal_set(1, j), j == 7) << j;
  }
  const std::vector<int> out_of_range{125};
  EXPECT_THROW(states.add({1, 2}, {Action::Up, Action::Up, Action::Up}, &out_of_range), std::invalid_argument);
  EXPECT_THROW(states.add({1, 2}, {Action::Up, Action::Up, Action::Up}), std::invalid_argument);
  LabelledStates plain(2, 3);
  EXPECT_FALSE(plain.has_optimal_sets());
  EXPECT_THROW(plain.add({1, 2}, {Action::Up, Action::Up, Action::Up}, &first), std::invalid_argument);
  EXPECT_EQ(states.rows(), 2);
}

// Fitted to the sets, the argmax lands in every row's set; the set loss's gradient
// is what moves it (the same network unfitted does not).
TEST(ImitationLearner, AJointNetworkFitsTheOptimalSets) {
  const LabelledStates states = expert_sets(64);
  ImitationLearner learner(states.inputs(), joint_action_count(2), {64, 64}, 0.25, small_fit(300, 16), 5);
  const double before = learner.accuracy(states, ImitationLearner::kJoint);
  learner.fit(states, ImitationLearner::kJoint);
  EXPECT_LT(before, 0.6);
  EXPECT_EQ(learner.accuracy(states, ImitationLearner::kJoint), 1.0);
}

// A test-sized DAgger run on FindingTreat 5x5/2/2, run to its end.
std::unique_ptr<ImitationTrainer> trained_5x5(bool joint, bool optimal_sets = false, bool symmetries = false) {
  TrainSpec spec;
  spec.method = TrainMethod::Imitation;
  spec.max_steps = 40;
  spec.dqn.hidden = {128, 128};
  spec.dqn.input_scale = 0.25;
  spec.imitation = {3, 400, 30, 64, 1e-3, 0.2};
  spec.imitation.joint = joint;
  spec.imitation.optimal_sets = optimal_sets;
  spec.imitation.symmetries = symmetries;
  auto trainer = std::make_unique<ImitationTrainer>(WorldSpec::finding_treat(), spec, 1);
  const std::atomic<bool> stop{false};
  trainer->run(stop, [](const ImitationProgress&) {});
  return trainer;
}

// The greedy networks end most episodes, and better after the networks' own states
// are labelled.
TEST(ImitationTrainer, LearnsFindingTreat5x5) {
  const auto trainer = trained_5x5(false);
  const auto& rounds = trainer->rounds();
  ASSERT_EQ(rounds.size(), 3u);
  EXPECT_GT(rounds.back().states, rounds.front().states);
  for (double accuracy : rounds.back().accuracy) EXPECT_GT(accuracy, 0.9);
  EXPECT_LT(rounds.back().greedy_mean_steps, rounds.front().greedy_mean_steps);
  EXPECT_EQ(trainer->episodes_done(), 1200);
}

// The joint run two tests look at, trained once.
const ImitationTrainer* joint_5x5() {
  static const auto trainer = trained_5x5(true);
  return trainer.get();
}

// train.imitation.joint: one network fitted, deployed to every scout with its role;
// the team it makes ends most episodes, and better than after round 0.
TEST(ImitationTrainer, AJointRunDeploysOneNetworkToEveryScout) {
  const ImitationTrainer* trainer = joint_5x5();
  const auto& rounds = trainer->rounds();
  ASSERT_EQ(rounds.size(), 3u);
  ASSERT_EQ(rounds.back().accuracy.size(), 1u);  // the joint network's
  EXPECT_GT(rounds.back().accuracy[0], 0.8);
  EXPECT_LT(rounds.back().greedy_mean_steps, rounds.front().greedy_mean_steps);
  const std::vector<QNetwork> nets = trainer->networks();
  ASSERT_EQ(nets.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(nets[i].outputs(), 25);
    EXPECT_EQ(nets[i].joint().scouts, 2);
    EXPECT_EQ(nets[i].joint().scout_index, i);
  }
  EXPECT_EQ(nets[0].to_tensors().tensors.at("0.weight").data, nets[1].to_tensors().tensors.at("0.weight").data);
}

// train.imitation.optimal_sets: round 0 walks the expert as before (the same states),
// and the set-fitted team ends its episodes sooner than the one-label team does.
TEST(ImitationTrainer, OptimalSetsWalkTheSameExpertAndFitBetter) {
  const ImitationTrainer* one_label = joint_5x5();
  const auto sets = trained_5x5(true, true);
  EXPECT_EQ(sets->rounds().front().states, one_label->rounds().front().states);
  EXPECT_GT(sets->rounds().back().accuracy[0], one_label->rounds().back().accuracy[0]);
  EXPECT_LE(sets->rounds().back().greedy_mean_steps, one_label->rounds().back().greedy_mean_steps);
}

// train.imitation.symmetries: round 0 walks the same expert, and every state it
// labels comes with its seven images.
TEST(ImitationTrainer, SymmetriesLabelEightStatesForEachVisited) {
  const ImitationTrainer* one_label = joint_5x5();
  const auto images = trained_5x5(true, true, true);
  EXPECT_EQ(images->rounds().front().states, 8 * one_label->rounds().front().states);
  EXPECT_GT(images->rounds().back().accuracy[0], 0.8);
  EXPECT_LT(images->rounds().back().greedy_mean_steps, images->rounds().front().greedy_mean_steps);
}

}  // namespace
}  // namespace gs
