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

TEST(BitFrame, RefusesToGrowPastCapacity) {
  BitFrame f;
  f.append(0, 64);
  for (int i = 1; i < BitFrame::kMaxWords; ++i) f.append(0, 64);
  EXPECT_THROW(f.append(1, 1), std::length_error);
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
