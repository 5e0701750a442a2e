#include "gs/link/vote.h"

#include <gtest/gtest.h>

#include <vector>

#include "gs/base/rng.h"

namespace gs {
namespace {

TEST(MajorityVote, TakesTheMajorityOfEachBit) {
  const std::vector<BitFrame> copies = {BitFrame::parse("1100"), BitFrame::parse("1010"),
                                        BitFrame::parse("1001")};
  BitFrame out;
  majority_vote(copies.data(), 3, out);
  EXPECT_EQ(out.to_string(), "1000");
}

TEST(MajorityVote, TiesGoToZero) {
  const std::vector<BitFrame> copies = {BitFrame::parse("10"), BitFrame::parse("01")};
  BitFrame out;
  majority_vote(copies.data(), 2, out);
  EXPECT_EQ(out.to_string(), "00");
}

TEST(MajorityVote, AgreesWithCountingBitByBitForEveryCopyCount) {
  Rng rng(3);
  for (int count = 1; count <= kMaxCopies; count += (count < 12 ? 1 : 17)) {
    std::vector<BitFrame> copies(static_cast<size_t>(count));
    for (auto& c : copies)
      for (int w = 0; w < 3; ++w) c.append(rng.next(), w < 2 ? 64 : 37);
    BitFrame out;
    majority_vote(copies.data(), count, out);
    ASSERT_EQ(out.size(), 165);
    for (int i = 0; i < out.size(); ++i) {
      int ones = 0;
      for (const auto& c : copies) ones += c.bit(i) ? 1 : 0;
      ASSERT_EQ(out.bit(i), 2 * ones > count) << "count " << count << " bit " << i;
    }
  }
}

TEST(MajorityVote, RejectsMismatchedSizesAndBadCounts) {
  const std::vector<BitFrame> copies = {BitFrame::parse("10"), BitFrame::parse("011")};
  BitFrame out;
  EXPECT_THROW(majority_vote(copies.data(), 2, out), std::invalid_argument);
  EXPECT_THROW(majority_vote(copies.data(), 0, out), std::invalid_argument);
}

TEST(MajorityVote, OverErasuresCountsOnlyTheCopiesThatKeptABit) {
  // bit 0: kept by all, 2 of 3 ones -> 1; bit 1: copy 0 (a 1) erased, the other two
  // split -> tie -> 0; bit 2: only copy 2 kept it, a 1 -> 1; bit 3: all erased -> 0.
  const std::vector<BitFrame> copies = {BitFrame::parse("1100"), BitFrame::parse("1000"), BitFrame::parse("0111")};
  const std::vector<BitFrame> erased = {BitFrame::parse("0111"), BitFrame::parse("0011"), BitFrame::parse("0001")};
  BitFrame out;
  majority_vote(copies.data(), erased.data(), 3, out);
  EXPECT_EQ(out.to_string(), "1010");
  // With nothing erased it is the plain vote.
  const std::vector<BitFrame> none(3, BitFrame::parse("0000"));
  BitFrame plain;
  majority_vote(copies.data(), none.data(), 3, out);
  majority_vote(copies.data(), 3, plain);
  EXPECT_EQ(out, plain);
}

}  // namespace
}  // namespace gs
