#include "gs/world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gs/base/rng.h"

namespace gs {
namespace {

constexpr Action U = Action::Up, L = Action::Left, R = Action::Right, D = Action::Down, S = Action::Stay;

World finding_treat(Cell guide, std::vector<Cell> scouts, std::vector<Cell> treats) {
  World w(WorldSpec::finding_treat());
  w.place(guide, scouts, treats);
  return w;
}

World spread(Cell guide, std::vector<Cell> scouts, std::vector<Cell> goals) {
  World w(WorldSpec::spread());
  w.place(guide, scouts, goals);
  return w;
}

// The play digest tells apart runs whose states, lengths and returns agree: a move
// blocked by the grid's edge leaves the world as STAY would, but it is another play.
TEST(World, PlayDigestFollowsTheJointActionsNotTheStates) {
  World a = finding_treat({0, 0}, {{2, 2}, {4, 4}}, {{0, 4}, {4, 0}});
  World b = a, c = a;
  EXPECT_EQ(a.play_digest(), 0U);
  a.step({S, D});  // scout 2 walks into the bottom edge: blocked
  b.step({S, S});
  c.step({S, D});
  Fields fa, fb;
  a.observe(fa);
  b.observe(fb);
  EXPECT_EQ(fa, fb);
  EXPECT_NE(a.play_digest(), b.play_digest());
  EXPECT_EQ(a.play_digest(), c.play_digest());
  // The same actions split differently over steps are another play.
  World d = finding_treat({0, 0}, {{2, 2}, {4, 4}}, {{0, 4}, {4, 0}}), e = d;
  d.step({S, S});
  d.step({D, S});
  e.step({S, S});
  e.step({S, D});
  EXPECT_NE(d.play_digest(), e.play_digest());
  a.reset(7);
  EXPECT_EQ(a.play_digest(), 0U);
  EXPECT_EQ(digest_hex(0x00ab00000000cdefULL), "00ab00000000cdef");
}

TEST(FindingTreat, EachStepWithoutEatingCostsOnePlusTwoPerRemainingTreat) {
  World w = finding_treat({0, 0}, {{2, 2}, {4, 4}}, {{0, 4}, {4, 0}});
  const StepOutcome out = w.step({S, S});
  EXPECT_EQ(out.reward, -5);
  EXPECT_FALSE(out.done);
  EXPECT_EQ(w.steps(), 1);
}

TEST(FindingTreat, EatingATreatPaysTenAndDropsItFromTheObservation) {
  World w = finding_treat({0, 0}, {{0, 3}, {4, 4}}, {{0, 4}, {4, 0}});
  Fields obs;
  w.observe(obs);
  EXPECT_EQ(obs, (Fields{0, 0, 0, 3, 4, 4, 0, 4, 4, 0}));
  const StepOutcome out = w.step({R, S});
  EXPECT_EQ(out.eaten, 1);
  EXPECT_EQ(out.reward, 10 - 1 - 2);
  w.observe(obs);
  // The eaten treat's slot is dropped and the tail zero-filled.
  EXPECT_EQ(obs, (Fields{0, 0, 0, 4, 4, 4, 4, 0, 0, 0}));
}

TEST(FindingTreat, EatingTheLastTreatEndsTheEpisodeWithNine) {
  World w = finding_treat({2, 2}, {{0, 3}, {3, 0}}, {{0, 4}, {4, 0}});
  EXPECT_EQ(w.step({R, S}).reward, 7);
  const StepOutcome out = w.step({S, D});
  EXPECT_EQ(out.reward, 9);
  EXPECT_TRUE(out.done);
  EXPECT_TRUE(w.done());
  EXPECT_THROW(w.step({S, S}), std::logic_error);
}

TEST(FindingTreat, EatingBothTreatsInOneStepPaysForBoth) {
  World w = finding_treat({2, 2}, {{0, 3}, {3, 0}}, {{0, 4}, {4, 0}});
  const StepOutcome out = w.step({R, D});
  EXPECT_EQ(out.eaten, 2);
  EXPECT_EQ(out.reward, 19);
  EXPECT_TRUE(out.done);
}

TEST(FindingTreat, ScoutTwoMayEnterTheCellScoutOneJustLeft) {
  World w = finding_treat({0, 0}, {{2, 2}, {2, 1}}, {{4, 4}, {4, 3}});
  const StepOutcome out = w.step({R, R});
  EXPECT_EQ(out.collisions, 0);
  EXPECT_EQ(w.scouts()[0], (Cell{2, 3}));
  EXPECT_EQ(w.scouts()[1], (Cell{2, 2}));
}

TEST(FindingTreat, ScoutOneCannotEnterTheCellScoutTwoIsAboutToLeave) {
  // Moves are sequential in id order: scout 2 still stands there when scout 1 moves.
  World w = finding_treat({0, 0}, {{2, 1}, {2, 2}}, {{4, 4}, {4, 3}});
  const StepOutcome out = w.step({R, R});
  EXPECT_EQ(out.collisions, 1);
  EXPECT_EQ(w.scouts()[0], (Cell{2, 1}));
  EXPECT_EQ(w.scouts()[1], (Cell{2, 3}));
}

TEST(FindingTreat, WallsAndTheGuideBlockMoves) {
  World w = finding_treat({1, 1}, {{0, 1}, {4, 4}}, {{2, 3}, {3, 2}});
  StepOutcome out = w.step({U, R});  // off the top, off the right
  EXPECT_EQ(out.collisions, 2);
  out = w.step({D, D});  // onto the guide; off the bottom
  EXPECT_EQ(out.collisions, 2);
  EXPECT_EQ(w.scouts()[0], (Cell{0, 1}));
  EXPECT_EQ(w.scouts()[1], (Cell{4, 4}));
  EXPECT_EQ(w.guide(), (Cell{1, 1}));
}

TEST(Spread, HoldingEveryGoalEndsWithNinetyNine) {
  World w = spread({1, 1}, {{0, 1}, {2, 1}}, {{0, 0}, {2, 2}});
  const StepOutcome out = w.step({L, R});
  EXPECT_EQ(out.reward, 99);
  EXPECT_TRUE(out.done);
}

TEST(Spread, PaysForCollisionsAndTenTimesTheDistanceToTheNearestGoal) {
  World w = spread({1, 1}, {{0, 1}, {2, 1}}, {{0, 0}, {2, 2}});
  const StepOutcome out = w.step({U, S});  // scout 1 hits the wall
  EXPECT_EQ(out.collisions, 1);
  EXPECT_EQ(out.reward, -1 - 2 - 20);
}

TEST(Spread, TruncatesTheDistanceTerm) {
  // Distances sqrt(2) and 2: 10 * 3.414 = 34.14 -> 34.
  World w = spread({2, 2}, {{1, 2}, {0, 2}}, {{0, 0}, {2, 1}});
  EXPECT_EQ(w.step({S, S}).reward, -35);
}

TEST(Spread, LeavingAGoalUncapturesIt) {
  World w = spread({1, 1}, {{0, 0}, {2, 1}}, {{0, 0}, {2, 2}});
  const StepOutcome out = w.step({R, R});  // scout 1 leaves goal (0,0) as scout 2 takes (2,2)
  EXPECT_FALSE(out.done);
  EXPECT_EQ(out.reward, -1 - 10);
  Fields obs;
  w.observe(obs);
  EXPECT_EQ(obs, (Fields{1, 1, 0, 1, 2, 2, 0, 0, 2, 2}));  // goals always observed
}

TEST(World, ResetIsDeterministicBySeedAndPlacesEverythingApart) {
  World a(WorldSpec::finding_treat());
  World b(WorldSpec::finding_treat());
  Fields fa, fb;
  int differing = 0;
  for (uint64_t seed = 0; seed < 500; ++seed) {
    a.reset(seed);
    b.reset(seed);
    a.observe(fa);
    b.observe(fb);
    ASSERT_EQ(fa, fb);
    std::set<std::pair<int, int>> cells;
    for (size_t i = 0; i < fa.size(); i += 2) cells.insert({fa[i], fa[i + 1]});
    ASSERT_EQ(cells.size(), 5U) << "seed " << seed;
    b.reset(seed + 1000);
    b.observe(fb);
    differing += fa != fb;
  }
  EXPECT_GT(differing, 490);
}

TEST(World, PlacementIsUniformOverCells) {
  World w(WorldSpec::finding_treat());
  std::vector<int> guide_at(25, 0);
  const int n = 25000;
  for (int e = 0; e < n; ++e) {
    w.reset(episode_seed(SeedStream::Eval, 1, static_cast<uint64_t>(e)));
    ++guide_at[static_cast<size_t>(w.guide().row * 5 + w.guide().col)];
  }
  for (int c : guide_at) EXPECT_NEAR(c, n / 25, 5 * std::sqrt(n / 25.0));
}

TEST(World, RendersTheGridLikeTheSeed) {
  World w = finding_treat({0, 0}, {{1, 1}, {2, 2}}, {{0, 2}, {2, 0}});
  EXPECT_EQ(w.render(),
            " | G . T . . \n"
            " | . 1 . . . \n"
            " | T . 2 . . \n"
            " | . . . . . \n"
            " | . . . . . \n"
            "-------------\n"
            "Treats: 2\n"
            "Treat Pos: (0,2) (2,0)\n");
}

TEST(World, RejectsSpecsTheGridCannotHold) {
  WorldSpec spec = WorldSpec::finding_treat();
  spec.grid = 2;  // 4 cells, 5 needed
  EXPECT_THROW({ World w(spec); }, std::invalid_argument);
  const auto errors = validate(spec);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].key, "grid");
  EXPECT_EQ(errors[0].message, "a 2x2 grid has 4 cells but the guide, 2 scouts and 2 items need 5");
}

TEST(World, GeneralisesToMoreScoutsAndItems) {
  WorldSpec spec{Scenario::FindingTreat, 10, 8, 8, {}};
  World w(spec);
  w.reset(3);
  Fields obs;
  w.observe(obs);
  EXPECT_EQ(obs.size(), 34U);
  EXPECT_EQ(w.step(std::vector<Action>(8, S)).reward, -1 - 16);
}

TEST(World, PlaceRejectsOverlapsAndOffGridCells) {
  World w(WorldSpec::finding_treat());
  EXPECT_THROW(w.place({0, 0}, {{0, 0}, {1, 1}}, {{2, 2}, {3, 3}}), std::invalid_argument);
  EXPECT_THROW(w.place({0, 0}, {{5, 0}, {1, 1}}, {{2, 2}, {3, 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace gs
