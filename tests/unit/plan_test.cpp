#include <gtest/gtest.h>

#include <stdexcept>

#include "gs/base/rng.h"
#include "gs/plan/floor.h"
#include "gs/plan/optimal.h"
#include "gs/plan/prioritised.h"
#include "gs/plan/relaxation.h"

namespace gs {
namespace {

int relaxed(const WorldSpec& spec, const Placement& start) {
  return Relaxation(spec, start).bound(start.scouts, all_alive(start));
}

double share(const LengthCounts& lengths, int length) {
  const auto found = lengths.count.find(length);
  return found == lengths.count.end() ? 0.0 : 100.0 * static_cast<double>(found->second) / static_cast<double>(lengths.total());
}

TEST(Floor, FindingTreat5x5Is3363OverEveryPlacement) {
  const LengthCounts lengths = enumerate_optimal_lengths(WorldSpec::finding_treat());
  EXPECT_EQ(lengths.total(), 25ull * 24 / 2 * 23 * 22 * 21);
  EXPECT_NEAR(lengths.mean(), 3.363, 5e-4);
  const double percent[] = {0, 3.6, 20.3, 32.3, 27.8, 12.7, 3.0, 0.4};
  for (int length = 1; length <= 7; ++length) EXPECT_NEAR(share(lengths, length), percent[length], 0.05) << length;
  // A handful of placements (8 in 3,187,800) need 8 steps: 0.0% in the targets' table.
  EXPECT_EQ(lengths.count.rbegin()->first, 8);
  EXPECT_LT(share(lengths, 8), 0.05);
}

TEST(Floor, Spread3x3Is2092OverEveryPlacement) {
  const LengthCounts lengths = enumerate_optimal_lengths(WorldSpec::spread());
  EXPECT_EQ(lengths.total(), 9ull * 8 / 2 * 7 * 6 * 5);
  EXPECT_NEAR(lengths.mean(), 2.092, 5e-4);
  const double percent[] = {0, 22.2, 49.6, 25.0, 3.1, 0.1};
  for (int length = 1; length <= 5; ++length) EXPECT_NEAR(share(lengths, length), percent[length], 0.05) << length;
}

TEST(Optimum, OneStepWhenEachScoutStandsBesideATreat) {
  const Placement start{{4, 4}, {{0, 0}, {2, 2}}, {{0, 1}, {2, 3}}};
  EXPECT_EQ(relaxed(WorldSpec::finding_treat(), start), 1);
  EXPECT_EQ(optimal_length(WorldSpec::finding_treat(), start), 1);
}

TEST(Optimum, RoutesGoAroundTheGuide) {
  // Scout 1 cannot walk through the guide to (2,3) (4 steps round it), so the best
  // split sends it to (4,4) and scout 2 to (2,3): 5 steps each.
  const Placement start{{2, 2}, {{2, 1}, {0, 0}}, {{2, 3}, {4, 4}}};
  EXPECT_EQ(relaxed(WorldSpec::finding_treat(), start), 5);
  EXPECT_EQ(optimal_length(WorldSpec::finding_treat(), start), 5);
}

// Spread on the 3x3 ring round a guide in the centre, goals at (0,2) and (1,2): the
// front scout takes the far goal, the one behind it the near one.
TEST(Optimum, AScoutMayEnterTheCellALowerIdScoutLeftInTheSameStep) {
  const Placement start{{1, 1}, {{0, 1}, {0, 0}}, {{0, 2}, {1, 2}}};
  EXPECT_EQ(relaxed(WorldSpec::spread(), start), 2);
  EXPECT_EQ(optimal_length(WorldSpec::spread(), start), 2);
}

TEST(Optimum, BlockingMakesItLongerThanTheRelaxation) {
  // The same with the ids swapped: scout 1, behind, moves first into a cell scout 2
  // has not left yet, and is blocked; the relaxation, which ignores that, says 2.
  const Placement start{{1, 1}, {{0, 0}, {0, 1}}, {{0, 2}, {1, 2}}};
  EXPECT_EQ(relaxed(WorldSpec::spread(), start), 2);
  EXPECT_EQ(optimal_length(WorldSpec::spread(), start), 3);
}

TEST(Optimum, SpreadWithMoreGoalsThanScoutsNeverEnds) {
  WorldSpec spec = WorldSpec::spread();
  spec.items = 3;
  const Placement start{{1, 1}, {{0, 0}, {0, 1}}, {{0, 2}, {1, 2}, {2, 2}}};
  EXPECT_THROW(optimal_length(spec, start), std::invalid_argument);
}

void expect_bounds_hold(const WorldSpec& spec, int placements) {
  for (int i = 0; i < placements; ++i) {
    const Placement start = drawn_placement(spec, episode_seed(SeedStream::Eval, 7, static_cast<uint64_t>(i)));
    const auto plan = constructed_plan(spec, start);
    ASSERT_TRUE(plan) << "placement " << i;
    EXPECT_EQ(plan->collisions, 0) << "placement " << i;
    const int lower = relaxed(spec, start);
    const int exact = optimal_length(spec, start);
    EXPECT_LE(lower, exact) << "placement " << i;
    EXPECT_LE(exact, static_cast<int>(plan->steps.size())) << "placement " << i;
    EXPECT_EQ(optimal_length(spec, start, static_cast<int>(plan->steps.size())), exact) << "placement " << i;
  }
}

TEST(Bounds, RelaxationAtMostExactAtMostConstructedPlanFindingTreat) {
  expect_bounds_hold(WorldSpec::finding_treat(), 40);
  expect_bounds_hold({Scenario::FindingTreat, 5, 3, 3, {}}, 10);
}

TEST(Bounds, RelaxationAtMostExactAtMostConstructedPlanSpread) {
  expect_bounds_hold(WorldSpec::spread(), 40);
  expect_bounds_hold({Scenario::Spread, 4, 3, 2, {}}, 10);
}

TEST(Bounds, RelaxationAtMostExactAtMostConstructedPlanOnBiggerWorlds) {
  expect_bounds_hold({Scenario::FindingTreat, 7, 3, 3, {}}, 30);
  expect_bounds_hold({Scenario::Spread, 5, 3, 3, {}}, 30);
}

TEST(Bounds, ASpreadScoutRestsOnItsGoalNotPastIt) {
  // Evaluation placement 6094 of seed 1: a scout passes its goal early and must come
  // back to hold it once the others have gone by.
  const WorldSpec spec{Scenario::Spread, 5, 3, 3, {}};
  const auto plan = constructed_plan(spec, drawn_placement(spec, episode_seed(SeedStream::Eval, 1, 6094)));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->collisions, 0);
}

TEST(Bounds, TheConstructedPlanEndsTheEpisodeThroughWorld) {
  const WorldSpec spec{Scenario::FindingTreat, 10, 8, 8, {}};
  for (uint64_t i = 0; i < 5; ++i) {
    const Placement start = drawn_placement(spec, episode_seed(SeedStream::Eval, 1, i));
    const auto plan = constructed_plan(spec, start);
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->collisions, 0);
    World world(spec);
    world.place(start.guide, start.scouts, start.items);
    for (size_t t = 0; t < plan->steps.size(); ++t) EXPECT_EQ(world.step(plan->steps[t]).done, t + 1 == plan->steps.size());
    EXPECT_LE(relaxed(spec, start), static_cast<int>(plan->steps.size()));
  }
}

TEST(Floor, SampledPlacementsAreTheSameForTheSameSeed) {
  FloorSpec floor{FloorMethod::ExactSampled, 60, 3};
  const FloorResult a = compute_floor(WorldSpec::finding_treat(), floor);
  const FloorResult b = compute_floor(WorldSpec::finding_treat(), floor);
  EXPECT_EQ(a.optimum.count, b.optimum.count);
  EXPECT_EQ(a.lower.count, b.lower.count);
  EXPECT_EQ(a.upper.count, b.upper.count);
  EXPECT_EQ(a.placements, 60u);
  floor.seed = 4;
  EXPECT_NE(compute_floor(WorldSpec::finding_treat(), floor).optimum.count, a.optimum.count);
}

TEST(Floor, TheMethodFollowsTheWorldsSize) {
  EXPECT_EQ(default_floor_method(WorldSpec::finding_treat()), FloorMethod::ExactEnumeration);
  EXPECT_EQ(default_floor_method(WorldSpec::spread()), FloorMethod::ExactEnumeration);
  EXPECT_EQ(default_floor_method({Scenario::FindingTreat, 7, 3, 3, {}}), FloorMethod::ExactSampled);
  EXPECT_EQ(default_floor_method({Scenario::Spread, 5, 3, 3, {}}), FloorMethod::ExactSampled);
  EXPECT_EQ(default_floor_method({Scenario::FindingTreat, 10, 8, 8, {}}), FloorMethod::Bounds);
}

}  // namespace
}  // namespace gs
