#include "gs/learn/imitation.h"

#include <gtest/gtest.h>

#include <atomic>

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

// A test-sized DAgger run on FindingTreat 5x5/2/2: the greedy networks end most
// episodes, and better after the networks' own states are labelled.
TEST(ImitationTrainer, LearnsFindingTreat5x5) {
  TrainSpec spec;
  spec.method = TrainMethod::Imitation;
  spec.max_steps = 40;
  spec.dqn.hidden = {128, 128};
  spec.dqn.input_scale = 0.25;
  spec.imitation = {3, 400, 30, 64, 1e-3, 0.2};
  ImitationTrainer trainer(WorldSpec::finding_treat(), spec, 1);
  const std::atomic<bool> stop{false};
  trainer.run(stop, [](const ImitationProgress&) {});
  const auto& rounds = trainer.rounds();
  ASSERT_EQ(rounds.size(), 3u);
  EXPECT_GT(rounds.back().states, rounds.front().states);
  for (double accuracy : rounds.back().accuracy) EXPECT_GT(accuracy, 0.9);
  EXPECT_LT(rounds.back().greedy_mean_steps, rounds.front().greedy_mean_steps);
  EXPECT_EQ(trainer.episodes_done(), 1200);
}

}  // namespace
}  // namespace gs
