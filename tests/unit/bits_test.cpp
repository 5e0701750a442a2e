#include "gs/link/bits.h"

#include <gtest/gtest.h>

namespace gs {
namespace {

TEST(BitFrame, AppendsMostSignificantBitFirst) {
  BitFrame f;
  f.append(0b101, 3);
  f.append(0xF0, 8);
  EXPECT_EQ(f.size(), 11);
  EXPECT_EQ(f.to_string(), "10111110000");
  EXPECT_EQ(f.read(0, 3), 0b101U);
  EXPECT_EQ(f.read(3, 8), 0xF0U);
}

TEST(BitFrame, ReadsAndWritesAcrossWordBoundaries) {
  BitFrame f;
  f.append(0, 60);
  f.append(0xABCD, 16);
  EXPECT_EQ(f.read(60, 16), 0xABCDU);
  EXPECT_EQ(f.read(62, 8), 0xAFU);  // 1010 1011 1100 1101 from bit 62: 10 1011 11
  EXPECT_EQ(f.word_count(), 2);
}

TEST(BitFrame, ParsesWithSeparatorsAndRoundTrips) {
  const BitFrame f = BitFrame::parse("0000 0001_1111|0000");
  EXPECT_EQ(f.to_string(), "0000000111110000");
  EXPECT_EQ(BitFrame::parse(f.to_string()), f);
}

TEST(BitFrame, ParseNamesTheBadCharacter) {
  try {
    BitFrame::parse("0102");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bit string: character 4 is '2', expected '0' or '1'");
  }
}

TEST(BitFrame, GrowsPastItsInlineWordsAndKeepsEveryBit) {
  // 3,000 bits: past the inline words, onto the heap, through copies and a clear.
  BitFrame f;
  for (int i = 0; i < 3000; ++i) f.append((i % 7 == 0 || i % 11 == 0) ? 1U : 0U, 1);
  ASSERT_EQ(f.size(), 3000);
  EXPECT_EQ(f.word_count(), 47);
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(f.bit(i), i % 7 == 0 || i % 11 == 0) << i;
  EXPECT_EQ(f.read(BitFrame::kInlineBits - 3, 6), 0b011000U);  // 1021..1026: 1022 = 7 * 146, 1023 = 11 * 93
  BitFrame copy = f;
  EXPECT_EQ(copy, f);
  copy.flip(2999);
  EXPECT_NE(copy, f);
  EXPECT_EQ(popcount_diff(copy, f), 1);
  EXPECT_EQ(copy.word(46) & ~copy.word_mask(46), 0U);  // past size() stays zero
  copy.clear();
  EXPECT_EQ(copy.size(), 0);
  copy.append(0b101, 3);
  EXPECT_EQ(copy.to_string(), "101");
  EXPECT_EQ(copy.word(1), 0U);  // the heap words a clear left behind are zero
  copy.reset(2000);
  for (int w = 0; w < copy.word_count(); ++w) EXPECT_EQ(copy.word(w), 0U);
}

TEST(BitFrame, RefusesALengthPastItsGuard) {
  BitFrame f;
  EXPECT_THROW(f.reset(BitFrame::kMaxBits + 1), std::length_error);
  EXPECT_THROW(f.reset(-1), std::length_error);
  f.append(0, 64);
  EXPECT_THROW(f.read(1000, 30), std::out_of_range);
}

TEST(BitFrame, EqualityAndDistanceIgnoreNothingInsideTheFrame) {
  BitFrame a = BitFrame::parse("1100110011");
  BitFrame b = a;
  EXPECT_EQ(a, b);
  b.flip(9);
  EXPECT_NE(a, b);
  b.flip(0);
  EXPECT_EQ(popcount_diff(a, b), 2);
}

}  // namespace
}  // namespace gs
