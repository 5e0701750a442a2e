#include "gs/link/copy_policy.h"

#include <gtest/gtest.h>

#include <vector>

namespace gs {
namespace {

TEST(AdaptiveCopies, StartsAtFiveAndGrowsByTwoWhenThirtyPercentOfThreeFail) {
  AdaptiveCopies p({});
  EXPECT_EQ(p.copies(), 5);
  EXPECT_EQ(p.on_voted(true), 0);
  EXPECT_EQ(p.on_voted(false), 0);  // 1 of 2: too few frames yet
  EXPECT_EQ(p.on_voted(true), 7);   // 1 of 3 = 33% >= 30%
  EXPECT_EQ(p.copies(), 7);
}

TEST(AdaptiveCopies, FollowsTheSeedsSequenceUpToTheCapAndNeverShrinks) {
  AdaptiveCopies p({});
  std::vector<int> broadcasts;
  // A channel where every frame fails: V grows 5 -> 7 -> 9 -> 10 every 3 frames.
  for (int i = 0; i < 15; ++i)
    if (int v = p.on_voted(false)) broadcasts.push_back(v);
  EXPECT_EQ(broadcasts, (std::vector<int>{7, 9, 10}));
  EXPECT_EQ(p.copies(), 10);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(p.on_voted(true), 0);
  EXPECT_EQ(p.copies(), 10);
}

TEST(AdaptiveCopies, CountsRestartAfterAnIncrease) {
  AdaptiveCopies p({});
  p.on_voted(false);
  p.on_voted(false);
  EXPECT_EQ(p.on_voted(false), 7);
  // Fresh counts: 3 passes then 1 failure is 25% of 4.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.on_voted(true), 0);
  EXPECT_EQ(p.on_voted(false), 0);
}

TEST(AdaptiveCopies, BelowThresholdKeepsV) {
  AdaptiveCopies p({});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(p.on_voted(i % 4 != 3), 0);  // never more than 25% failures
  EXPECT_EQ(p.copies(), 5);
}

TEST(AdaptiveCopies, AdoptsABroadcastAndRestartsItsCounts) {
  AdaptiveCopies p({});
  p.on_voted(false);
  p.on_voted(false);
  p.on_adjust(7);
  EXPECT_EQ(p.copies(), 7);
  EXPECT_EQ(p.on_voted(false), 0);  // the two earlier failures were forgotten
  EXPECT_EQ(p.on_voted(false), 0);
  EXPECT_EQ(p.on_voted(false), 9);
}

TEST(AdaptiveCopies, RejectsInconsistentParameters) {
  EXPECT_THROW(AdaptiveCopies({11, 2, 10, 3, 0.3}), std::invalid_argument);
  EXPECT_THROW(AdaptiveCopies({5, 0, 10, 3, 0.3}), std::invalid_argument);
  EXPECT_THROW(AdaptiveCopies({5, 2, 10, 3, 0.0}), std::invalid_argument);
  EXPECT_THROW(FixedCopies(0), std::invalid_argument);
  EXPECT_THROW(AdaptiveCopies({5, 2, 10, 3, 0.3, 0.3, 50, 1}), std::invalid_argument);  // lower_at >= threshold
  EXPECT_THROW(AdaptiveCopies({5, 2, 10, 3, 0.3, 0.05, 50, 6}), std::invalid_argument);  // floor above start
}

TEST(AdaptiveCopies, ShrinksAfterACalmWindowWhenAskedTo) {
  AdaptiveCopiesParams params;
  params.lower_at = 0.05;
  params.window = 20;
  params.floor = 1;
  AdaptiveCopies p(params);
  EXPECT_EQ(p.on_voted(false), 0);
  EXPECT_EQ(p.on_voted(false), 0);
  EXPECT_EQ(p.on_voted(false), 7);  // grows as the seed's rule does
  std::vector<int> changes;
  for (int i = 0; i < 100; ++i)
    if (int v = p.on_voted(true)) changes.push_back(v);
  EXPECT_EQ(changes, (std::vector<int>{5, 3, 1}));  // one step per calm window of 20, down to the floor
  EXPECT_EQ(p.copies(), 1);
}

TEST(AdaptiveCopies, AWindowWithFailuresAboveLowerAtKeepsV) {
  AdaptiveCopiesParams params;
  params.lower_at = 0.05;
  params.window = 20;
  AdaptiveCopies p(params);
  // 2 failures in each 20 (10%): below the 30% that grows V, above the 5% that shrinks it.
  for (int i = 0; i < 200; ++i) EXPECT_EQ(p.on_voted(i % 10 != 9), 0) << i;
  EXPECT_EQ(p.copies(), 5);
}

TEST(FixedCopies, NeverChanges) {
  FixedCopies p(1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(p.on_voted(false), 0);
  p.on_adjust(9);
  EXPECT_EQ(p.copies(), 1);
}

AdaptiveCopiesParams tracking_params() {
  AdaptiveCopiesParams p;
  p.start = p.cap = 10;
  p.step = 1;
  p.lower_at = 0.1;
  p.window = 4;
  p.floor = 1;
  return p;
}

TEST(LockedCopies, SendsTheCapUntilTheWholeTeamIsLocked) {
  LockedCopies v(2, tracking_params());
  EXPECT_EQ(v.copies(), 10);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(v.on_voted(true), 0);  // syncing frames never adapt V
  v.on_lock(0, true);
  EXPECT_EQ(v.copies(), 10);
  v.on_lock(1, true);
  EXPECT_EQ(v.copies(), 10);  // locked: the tracking V, which starts at the cap
}

TEST(LockedCopies, ShrinksOnCalmTrackingAndSyncsAgainAtTheCap) {
  LockedCopies v(2, tracking_params());
  v.on_lock(0, true);
  v.on_lock(1, true);
  int last = 0;
  for (int i = 0; i < 4; ++i) last = v.on_voted(true);
  EXPECT_EQ(last, 9);  // a calm window of 4: one block less, broadcast
  EXPECT_EQ(v.copies(), 9);
  v.on_lock(1, false);  // scout 2 lost its lock: the team syncs at the cap
  EXPECT_EQ(v.copies(), 10);
  v.on_lock(1, true);
  EXPECT_EQ(v.copies(), 9);  // and tracks on where it was
  v.begin_episode();          // a new episode syncs at the cap; the tracking V persists
  EXPECT_EQ(v.copies(), 10);
  v.on_lock(0, true);
  v.on_lock(1, true);
  EXPECT_EQ(v.copies(), 9);
}

TEST(LockedCopies, GrowsBackWhenTrackingFramesGoUnexplained) {
  LockedCopies v(1, tracking_params());
  v.on_lock(0, true);
  for (int i = 0; i < 16; ++i) v.on_voted(true);
  EXPECT_EQ(v.copies(), 6);
  int grown = 0;
  for (int i = 0; i < 3; ++i) grown = v.on_voted(false);  // 3 of 3 fail: past the threshold
  EXPECT_EQ(grown, 7);
  v.on_adjust(4);  // a peer's broadcast
  EXPECT_EQ(v.copies(), 4);
}

}  // namespace
}  // namespace gs
