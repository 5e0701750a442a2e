// The Message Recoverer on scripted histories. Field layout (FindingTreat 5x5):
// guide row, col; scout 1 row, col; scout 2 row, col; treat 1 row, col; treat 2 row, col.
#include "gs/scout/recoverer.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>

namespace gs {
namespace {

Message message(Fields fields, Verdict verdict) {
  Message m;
  m.fields = std::move(fields);
  m.verdict = verdict;
  return m;
}

MessageRecoverer finding_treat_recoverer(int self_index, RecovererParams params = {}) {
  return MessageRecoverer(WorldSpec::finding_treat(), self_index, params);
}

TEST(MessageRecoverer, PassedAndUncheckedFramesPassThroughUnchanged) {
  auto recoverer = finding_treat_recoverer(0);
  const Fields first{0, 4, 1, 1, 3, 3, 2, 2, 4, 0};
  EXPECT_EQ(recoverer.recover(message(first, Verdict::Passed)), first);
  recoverer.remember(first, true, Action::Right);
  // Differs from the anchors and from what recall would give: still untouched.
  const Fields second{4, 4, 0, 0, 0, 1, 1, 1, 1, 2};
  EXPECT_EQ(recoverer.recover(message(second, Verdict::Passed)), second);
  EXPECT_EQ(recoverer.recover(message(second, Verdict::Unchecked)), second);
}

TEST(MessageRecoverer, FailedFrameTakesAnchorsWeightedThreeToOneTiesToFirstSeen) {
  auto recoverer = finding_treat_recoverer(0);
  const Fields valid{0, 4, 1, 1, 3, 3, 2, 2, 4, 0};
  const Fields corrupt{4, 4, 1, 1, 3, 3, 0, 0, 0, 0};
  recoverer.recover(message(valid, Verdict::Passed));  // counts 3
  // With an empty history only the guide and items are rewritten.
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), valid);  // 3 vs 1
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), valid);  // 3 vs 2
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), valid);  // 3 vs 3: first seen
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), corrupt);  // 3 vs 4
}

TEST(MessageRecoverer, UncheckedFramesCountAsPassedForAnchors) {
  auto recoverer = finding_treat_recoverer(0);
  const Fields unchecked{0, 4, 1, 1, 3, 3, 2, 2, 4, 0};
  const Fields corrupt{4, 4, 1, 1, 3, 3, 0, 0, 0, 0};
  recoverer.recover(message(unchecked, Verdict::Unchecked));
  recoverer.recover(message(corrupt, Verdict::Failed));
  // Weight 1 would let the corrupt value win here (2 vs 1).
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), unchecked);
}

TEST(MessageRecoverer, AnchorsGuideCellAndWholeItemTupleSeparately) {
  auto recoverer = finding_treat_recoverer(0);
  recoverer.recover(message({0, 0, 3, 3, 3, 4, 1, 1, 2, 2}, Verdict::Failed));
  recoverer.recover(message({0, 1, 3, 3, 3, 4, 1, 1, 3, 3}, Verdict::Failed));
  // Guide (0, 1) is counted twice. Each item tuple once, so the first seen wins;
  // counting items one by one would give (1, 1), (3, 3) instead.
  EXPECT_EQ(recoverer.recover(message({0, 1, 3, 3, 3, 4, 4, 4, 3, 3}, Verdict::Failed)),
            (Fields{0, 1, 3, 3, 3, 4, 1, 1, 2, 2}));
}

TEST(MessageRecoverer, LeavesOwnAndOtherScoutsAsReceivedWithEmptyHistory) {
  auto recoverer = finding_treat_recoverer(1);
  const Fields received{0, 4, 9, 9, 7, 1, 2, 2, 4, 0};
  EXPECT_EQ(recoverer.recover(message(received, Verdict::Failed)), received);
}

TEST(MessageRecoverer, ReplaysOwnActionsFromLastValidFrame) {
  auto recoverer = finding_treat_recoverer(0);
  // An older valid entry, which the newer one below supersedes.
  recoverer.remember({0, 4, 4, 4, 4, 0, 2, 2, 4, 0}, true, Action::Stay);
  recoverer.remember({0, 4, 0, 2, 4, 4, 2, 2, 4, 0}, true, Action::Right);  // r: own (0, 2)
  const Fields corrupt{0, 4, 3, 3, 0, 0, 2, 2, 4, 0};
  recoverer.remember(corrupt, false, Action::Up);  // into the top wall: stays
  recoverer.remember(corrupt, false, Action::Left);
  recoverer.remember(corrupt, false, Action::Down);
  recoverer.remember(corrupt, false, Action::Down);
  // Own: (0,2) R (0,3) U (0,3) L (0,2) D (1,2) D (2,2). The other scout walks the
  // same 5 steps from (4,4) toward treat (2,2): (3,4) (3,3) (2,3) (2,2), then stays.
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), (Fields{0, 4, 2, 2, 2, 2, 2, 2, 4, 0}));
}

TEST(MessageRecoverer, OneStepRecallFromNewestEntryWhenNoValidEntry) {
  auto recoverer = finding_treat_recoverer(0);
  recoverer.remember({0, 4, 1, 1, 4, 4, 2, 2, 4, 0}, false, Action::Up);
  recoverer.remember({0, 4, 3, 2, 4, 4, 2, 2, 4, 0}, false, Action::Right);
  // Own: the newest entry's (3, 2) moved Right; the other scout as received.
  EXPECT_EQ(recoverer.recover(message({0, 4, 0, 0, 1, 4, 2, 2, 4, 0}, Verdict::Failed)),
            (Fields{0, 4, 3, 3, 1, 4, 2, 2, 4, 0}));
}

TEST(MessageRecoverer, OtherScoutsWalkGreedilyTowardNearestItemForStepsSinceRecall) {
  auto recoverer = finding_treat_recoverer(1);
  // r: scout 1 at (4, 4); its nearest treat is (0, 1) (distance 5 against 5.66).
  recoverer.remember({2, 0, 4, 4, 2, 2, 0, 0, 0, 1}, true, Action::Stay);
  const Fields corrupt{2, 0, 0, 0, 2, 2, 0, 0, 0, 1};
  recoverer.remember(corrupt, false, Action::Stay);
  recoverer.remember(corrupt, false, Action::Stay);
  // t - r = 3: (4,4) Up (3,4), Up (2,4) (ties Left (3,3), Up first), Left (2,3).
  const Fields third = recoverer.recover(message(corrupt, Verdict::Failed));
  EXPECT_EQ(third, (Fields{2, 0, 2, 3, 2, 2, 0, 0, 0, 1}));
  recoverer.remember(third, false, Action::Stay);
  // t - r = 4: then Up (1, 3) (ties Left (2, 2), Up first).
  EXPECT_EQ(recoverer.recover(message(corrupt, Verdict::Failed)), (Fields{2, 0, 1, 3, 2, 2, 0, 0, 0, 1}));
}

TEST(MessageRecoverer, RecallsValidEntryTwentyStepsBack) {
  auto recoverer = finding_treat_recoverer(0);
  recoverer.remember({0, 4, 0, 0, 4, 4, 2, 2, 4, 0}, true, Action::Stay);
  for (int i = 0; i < 19; ++i) recoverer.remember({0, 4, 3, 3, 3, 3, 2, 2, 4, 0}, false, Action::Stay);
  // Own stays at (0, 0); the other walks from (4, 4) to treat (2, 2) and waits there.
  EXPECT_EQ(recoverer.recover(message({0, 4, 1, 4, 1, 4, 2, 2, 4, 0}, Verdict::Failed)),
            (Fields{0, 4, 0, 0, 2, 2, 2, 2, 4, 0}));
}

TEST(MessageRecoverer, ForgetsValidEntryTwentyOneStepsBack) {
  auto recoverer = finding_treat_recoverer(0);
  recoverer.remember({0, 4, 0, 0, 4, 4, 2, 2, 4, 0}, true, Action::Stay);
  for (int i = 0; i < 20; ++i) recoverer.remember({0, 4, 3, 3, 3, 3, 2, 2, 4, 0}, false, Action::Stay);
  // No valid entry left: one-step recall for own, the other as received.
  EXPECT_EQ(recoverer.recover(message({0, 4, 1, 4, 1, 4, 2, 2, 4, 0}, Verdict::Failed)),
            (Fields{0, 4, 3, 3, 1, 4, 2, 2, 4, 0}));
}

TEST(MessageRecoverer, ZeroHistoryNeverRecalls) {
  auto recoverer = finding_treat_recoverer(0, {0, 3});
  recoverer.remember({0, 4, 0, 0, 4, 4, 2, 2, 4, 0}, true, Action::Right);
  const Fields received{0, 4, 1, 4, 1, 3, 2, 2, 4, 0};
  EXPECT_EQ(recoverer.recover(message(received, Verdict::Failed)), received);
}

TEST(MessageRecoverer, ResetForgetsAnchorsAndHistory) {
  auto recoverer = finding_treat_recoverer(0);
  const Fields valid{0, 4, 1, 1, 3, 3, 2, 2, 4, 0};
  recoverer.recover(message(valid, Verdict::Passed));
  recoverer.remember(valid, true, Action::Right);
  recoverer.reset();
  // Without the reset: guide (0, 4), treats (2, 2), (4, 0), own (1, 2), other (2, 3).
  const Fields received{4, 4, 0, 0, 0, 1, 0, 0, 1, 0};
  EXPECT_EQ(recoverer.recover(message(received, Verdict::Failed)), received);
}

TEST(MessageRecoverer, OffGridGarbageStaysPutWithoutCrashing) {
  auto recoverer = finding_treat_recoverer(0);
  // Own (5, 2) is one row below the grid: Up must not step it back onto (4, 2).
  recoverer.remember({0, 4, 5, 2, 255, 255, 2, 2, 4, 0}, true, Action::Up);
  const Fields received{0, 4, 1, 1, 1, 1, 200, 9, 7, 250};
  EXPECT_EQ(recoverer.recover(message(received, Verdict::Failed)), (Fields{0, 4, 5, 2, 255, 255, 200, 9, 7, 250}));

  auto fresh = finding_treat_recoverer(1);
  const Fields all_garbage(10, 255);
  fresh.remember(all_garbage, false, Action::Down);
  EXPECT_EQ(fresh.recover(message(all_garbage, Verdict::Failed)), all_garbage);
}

TEST(MessageRecoverer, GeneralisesToThreeScoutsAndThreeItems) {
  // 7x7: guide; scouts 1..3; items 1..3. This is scout 2 (index 1).
  const WorldSpec shape{Scenario::Spread, 7, 3, 3, {}};
  MessageRecoverer recoverer(shape, 1, {});
  const Fields valid{3, 3, 0, 0, 6, 6, 6, 0, 0, 6, 2, 1, 1, 2};
  Fields used = recoverer.recover(message(valid, Verdict::Passed));
  EXPECT_EQ(used, valid);
  recoverer.remember(used, true, Action::Left);

  // Scout 1 at (0, 0) is equally near items (2, 1) and (1, 2): the first wins.
  // Scout 3 at (6, 0) heads for (2, 1). One step each: Down (1, 0), Up (5, 0).
  used = recoverer.recover(message({9, 9, 0, 0, 0, 0, 0, 0, 9, 9, 9, 9, 9, 9}, Verdict::Failed));
  EXPECT_EQ(used, (Fields{3, 3, 1, 0, 6, 5, 5, 0, 0, 6, 2, 1, 1, 2}));
  recoverer.remember(used, false, Action::Up);

  // Two steps: scout 1 then Right (1, 1) (ties Down), scout 3 Up (4, 0); own (6,5) Up (5,5).
  used = recoverer.recover(message({1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3}, Verdict::Failed));
  EXPECT_EQ(used, (Fields{3, 3, 1, 1, 5, 5, 4, 0, 0, 6, 2, 1, 1, 2}));
}

TEST(MessageRecoverer, RejectsInvalidShapeIndexParamsAndSizes) {
  EXPECT_THROW(finding_treat_recoverer(2), std::invalid_argument);
  EXPECT_THROW(finding_treat_recoverer(-1), std::invalid_argument);
  EXPECT_THROW(finding_treat_recoverer(0, {-1, 3}), std::invalid_argument);
  EXPECT_THROW(finding_treat_recoverer(0, {20, 0}), std::invalid_argument);
  EXPECT_THROW(MessageRecoverer(WorldSpec{Scenario::FindingTreat, 5, 2, 0, {}}, 0, {}), std::invalid_argument);
  auto recoverer = finding_treat_recoverer(0);
  EXPECT_THROW(recoverer.recover(message(Fields(9, 0), Verdict::Passed)), std::invalid_argument);
  EXPECT_THROW(recoverer.remember(Fields(11, 0), true, Action::Stay), std::invalid_argument);
}

}  // namespace
}  // namespace gs
