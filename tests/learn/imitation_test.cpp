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

// A test-sized DAgger run on FindingTreat 5x5/2/2, run to its end.
std::unique_ptr<ImitationTrainer> trained_5x5(bool joint) {
  TrainSpec spec;
  spec.method = TrainMethod::Imitation;
  spec.max_steps = 40;
  spec.dqn.hidden = {128, 128};
  spec.dqn.input_scale = 0.25;
  spec.imitation = {3, 400, 30, 64, 1e-3, 0.2};
  spec.imitation.joint = joint;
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

// train.imitation.joint: one network fitted, deployed to every scout with its role;
// the team it makes ends most episodes, and better than after round 0.
TEST(ImitationTrainer, AJointRunDeploysOneNetworkToEveryScout) {
  const auto trainer = trained_5x5(true);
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

}  // namespace
}  // namespace gs
