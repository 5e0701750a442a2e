#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "gs/base/rng.h"
#include "gs/plan/expert.h"
#include "gs/plan/optimal.h"
#include "gs/plan/prioritised.h"

namespace gs {
namespace {

using A = Action;

TEST(Expert, EatsBothTreatsWhenEachScoutStandsBesideOne) {
  const Placement now{{4, 4}, {{0, 0}, {2, 2}}, {{0, 1}, {2, 3}}};
  Expert expert(WorldSpec::finding_treat());
  EXPECT_EQ(expert.joint_action(now), (std::vector<A>{A::Right, A::Right}));
}

// Spread on the 3x3 ring round the guide, goals (0,2) and (1,2). With the front
// scout moving first, both walk right at once: 2 steps.
TEST(Expert, TheScoutBehindFollowsIntoTheCellTheFrontOneLeaves) {
  const Placement now{{1, 1}, {{0, 1}, {0, 0}}, {{0, 2}, {1, 2}}};
  Expert expert(WorldSpec::spread());
  EXPECT_EQ(expert.joint_action(now), (std::vector<A>{A::Right, A::Right}));
}

// The ids swapped: scout 1 behind moves first, so walking right would be blocked by
// scout 2 (the relaxation's 2 steps are out of reach; the optimum is 3). The
// expert lets scout 2 go first while scout 1 stays.
TEST(Expert, WaitsWhereMovingWouldBeBlocked) {
  const Placement now{{1, 1}, {{0, 0}, {0, 1}}, {{0, 2}, {1, 2}}};
  Expert expert(WorldSpec::spread());
  EXPECT_EQ(expert.remaining_length(now), 3);
  EXPECT_EQ(expert.joint_action(now), (std::vector<A>{A::Stay, A::Right}));
}

// Mid-episode states: a drawn placement walked a few random joint steps.
std::vector<Placement> random_states(const WorldSpec& spec, int count, uint64_t seed) {
  std::vector<Placement> states;
  Rng rng(seed);
  World world(spec);
  for (uint64_t episode = 0; static_cast<int>(states.size()) < count; ++episode) {
    world.reset(episode_seed(SeedStream::Train, seed, episode));
    const uint32_t walk = rng.uniform(4);
    std::vector<Action> joint(static_cast<size_t>(spec.scouts));
    for (uint32_t t = 0; t < walk && !world.done(); ++t) {
      for (Action& a : joint) a = action_from_index(static_cast<int>(rng.uniform(kActionCount)));
      world.step(joint);
    }
    if (!world.done()) states.push_back({world.guide(), world.scouts(), world.items()});
  }
  return states;
}

// The label starts an optimal plan: its successor needs one step fewer (checked by
// exact A* alone, not the expert's shortcuts), or it ends a one-step episode.
void expect_labels_optimal(const WorldSpec& spec, int count) {
  Expert expert(spec);
  World world(spec);
  for (const Placement& now : random_states(spec, count, 7)) {
    const int optimum = optimal_length(spec, now);
    world.place(now.guide, now.scouts, now.items);
    const StepOutcome out = world.step(expert.joint_action(now));
    if (optimum == 1) {
      EXPECT_TRUE(out.done);
      continue;
    }
    ASSERT_FALSE(out.done);
    EXPECT_EQ(optimal_length(spec, {world.guide(), world.scouts(), world.items()}), optimum - 1);
  }
}

TEST(Expert, LabelsAreOptimalFindingTreat5x5) { expect_labels_optimal(WorldSpec::finding_treat(), 300); }
TEST(Expert, LabelsAreOptimalSpread3x3) { expect_labels_optimal(WorldSpec::spread(), 300); }

// The optimal set is exactly the joint actions whose successor needs one step fewer
// (exact A* over every joint action), in the tie-break's order: joint_action first.
void expect_optimal_sets_exact(const WorldSpec& spec, int count) {
  Expert expert(spec);
  World world(spec);
  for (const Placement& now : random_states(spec, count, 5)) {
    const int optimum = optimal_length(spec, now);
    const auto set = expert.optimal_joint_actions(now);
    ASSERT_FALSE(set.empty());
    EXPECT_EQ(set.front(), expert.joint_action(now));
    size_t optimal = 0;
    for (const auto& joint : joint_actions(spec.scouts)) {
      world.place(now.guide, now.scouts, now.items);
      const StepOutcome out = world.step(joint);
      const bool starts_optimal = out.done ? optimum == 1
                                           : optimal_length(spec, {world.guide(), world.scouts(), world.items()}) == optimum - 1;
      EXPECT_EQ(std::count(set.begin(), set.end(), joint), starts_optimal ? 1 : 0);
      optimal += starts_optimal;
    }
    EXPECT_EQ(set.size(), optimal);
  }
}

TEST(Expert, OptimalSetIsEveryJointActionThatStartsAnOptimalPlan) {
  expect_optimal_sets_exact(WorldSpec::finding_treat(), 100);
  expect_optimal_sets_exact(WorldSpec::spread(), 100);
}

WorldSpec bigger(WorldSpec spec, int grid, int scouts, int items) {
  spec.grid = grid;
  spec.scouts = scouts;
  spec.items = items;
  return spec;
}

TEST(Expert, LabelsAreOptimalOnTheBiggerWorlds) {
  expect_labels_optimal(bigger(WorldSpec::finding_treat(), 7, 3, 3), 60);
  expect_labels_optimal(bigger(WorldSpec::spread(), 5, 3, 3), 60);
}

const WorldSpec kFindingTreat10x10x8 = bigger(WorldSpec::finding_treat(), 10, 8, 8);

TEST(PlanExpert, LabelIsTheConstructedPlansFirstMove) {
  Expert expert(kFindingTreat10x10x8);
  for (const Placement& now : random_states(kFindingTreat10x10x8, 20, 13)) {
    const auto plan = constructed_plan(kFindingTreat10x10x8, now);
    ASSERT_TRUE(plan);
    EXPECT_EQ(expert.planned_action(now), plan->steps.front());
  }
}

// Replanning from each state the plan expert leads to keeps the first plan's length:
// the labels of one episode add up to a plan, not to a walk that changes its mind.
TEST(PlanExpert, FollowingItEndsTheEpisodeInTheConstructedPlansLength) {
  Expert expert(kFindingTreat10x10x8);
  World world(kFindingTreat10x10x8);
  for (uint64_t episode = 0; episode < 10; ++episode) {
    world.reset(episode_seed(SeedStream::Eval, 3, episode));
    const auto plan = constructed_plan(kFindingTreat10x10x8, {world.guide(), world.scouts(), world.items()});
    ASSERT_TRUE(plan);
    const int planned_length = static_cast<int>(plan->steps.size());
    int steps = 0;
    for (bool done = false; !done && steps <= planned_length; ++steps)
      done = world.step(expert.planned_action({world.guide(), world.scouts(), world.items()})).done;
    EXPECT_EQ(steps, planned_length) << "episode " << episode;
  }
}

// Not a check: the labelling rate, for docs/TRAINING.md.
TEST(Expert, LabelsPerSecond) {
  for (const WorldSpec& spec : {bigger(WorldSpec::finding_treat(), 7, 3, 3), bigger(WorldSpec::spread(), 5, 3, 3)}) {
    const auto states = random_states(spec, 2000, 11);
    Expert expert(spec);
    const auto start = std::chrono::steady_clock::now();
    for (const Placement& now : states) expert.joint_action(now);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ExpertStats& s = expert.stats();
    std::printf("%s %dx%d/%d: %.0f labels/s; per label %.1f successors, %.2f plans, %.3f A* searches\n",
                scenario_name(spec.scenario), spec.grid, spec.grid, spec.scouts, static_cast<double>(states.size()) / seconds,
                static_cast<double>(s.successors) / static_cast<double>(s.labels),
                static_cast<double>(s.plans) / static_cast<double>(s.labels),
                static_cast<double>(s.searches) / static_cast<double>(s.labels));
    Expert sets(spec);
    size_t members = 0;
    const auto sets_start = std::chrono::steady_clock::now();
    for (const Placement& now : states) members += sets.optimal_joint_actions(now).size();
    const double sets_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sets_start).count();
    std::printf("  optimal sets: %.0f/s, %.1f joint actions each; per set %.1f plans, %.3f A* searches\n",
                static_cast<double>(states.size()) / sets_seconds, static_cast<double>(members) / static_cast<double>(states.size()),
                static_cast<double>(sets.stats().plans) / static_cast<double>(states.size()),
                static_cast<double>(sets.stats().searches) / static_cast<double>(states.size()));
  }
  const auto states = random_states(kFindingTreat10x10x8, 500, 11);
  Expert expert(kFindingTreat10x10x8);
  const auto start = std::chrono::steady_clock::now();
  for (const Placement& now : states) expert.planned_action(now);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("finding_treat 10x10/8, plan expert: %.0f labels/s\n", static_cast<double>(states.size()) / seconds);
}

}  // namespace
}  // namespace gs
