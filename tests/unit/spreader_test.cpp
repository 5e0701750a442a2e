#include "gs/link/spreader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <vector>

namespace gs {
namespace {

TEST(Spreader, EveryCodedBitGetsItsShareOfTheChannel) {
  const Spreader s(330, 960);
  std::vector<int> count(330, 0);
  for (int i = 0; i < 960; ++i) ++count[static_cast<size_t>(s.source(i))];
  for (int c : count) EXPECT_TRUE(c == 2 || c == 3) << c;  // 960 / 330 = 2.9
}

TEST(Spreader, GatherInvertsSpreadWithTheRepetitionsAsVotes) {
  const Spreader s(7, 20);
  const BitFrame coded = BitFrame::parse("1011001");
  BitFrame channel;
  s.spread(coded, channel);
  ASSERT_EQ(channel.size(), 20);
  std::vector<int> soft(7, 0);
  s.gather(channel, soft.data());
  // 20 = 2 * 7 + 6: six coded bits get 3 votes, one gets 2, each of its own sign.
  int total = 0, twos = 0;
  for (int i = 0; i < 7; ++i) {
    const int v = soft[static_cast<size_t>(i)];
    EXPECT_EQ(v > 0, coded.bit(i)) << i;
    total += std::abs(v);
    twos += std::abs(v) == 2 ? 1 : 0;
  }
  EXPECT_EQ(total, 20);
  EXPECT_EQ(twos, 1);
}

TEST(Spreader, InterleavingSpreadsABurstOverFarApartCodedBits) {
  // 330 coded bits (6 per trellis step) in 960 channel bits. Any 330 consecutive
  // channel bits carry 330 different coded bits, and channel neighbours are at
  // least 12 coded bits (two trellis steps) apart: a burst never takes two votes
  // of one coded bit, nor a trellis step's worth of neighbours.
  const Spreader s(330, 960);
  for (int start = 0; start + 330 <= 960; start += 47) {
    std::set<int> seen;
    for (int i = start; i < start + 330; ++i) seen.insert(s.source(i));
    EXPECT_EQ(seen.size(), 330U) << start;
  }
  for (int i = 1; i < 960; ++i) {
    const int gap = std::abs(s.source(i) - s.source(i - 1));
    EXPECT_GE(std::min(gap, 330 - gap), 12) << i;
  }
  const Spreader plain(330, 960, false);  // repeated in order: neighbours stay neighbours
  EXPECT_EQ(plain.source(101) - plain.source(100), 1);
}

TEST(Spreader, PuncturesEvenlyWhenTheChannelIsShorter) {
  // 192 channel bits for 330 coded bits: 192 different coded bits, in every
  // stretch of 55 coded bits (a sixth of the trellis) between 25 and 40 of them.
  const Spreader s(330, 192);
  std::set<int> sent;
  for (int i = 0; i < 192; ++i) sent.insert(s.source(i));
  EXPECT_EQ(sent.size(), 192U);
  for (int start = 0; start < 330; start += 55) {
    const auto n = std::distance(sent.lower_bound(start), sent.lower_bound(start + 55));
    EXPECT_GE(n, 25) << start;
    EXPECT_LE(n, 40) << start;
  }
}

TEST(Spreader, RefusesAnEmptyOrOversizedChannel) {
  EXPECT_THROW(Spreader(100, 0), std::invalid_argument);
  EXPECT_THROW(Spreader(10, BitFrame::kMaxBits + 1), std::invalid_argument);
}

}  // namespace
}  // namespace gs
