#include "link_wire.h"

#include <gtest/gtest.h>

#include "gs/base/rng.h"

namespace gs {
namespace {

std::vector<BitFrame> random_copies(int count, int bits, uint64_t seed) {
  Rng rng(seed);
  std::vector<BitFrame> copies(static_cast<size_t>(count));
  for (auto& c : copies)
    for (int i = 0; i < bits; ++i) c.append(rng.next() & 1U, 1);
  return copies;
}

TEST(LinkWire, PacksCopiesBackToBackMsbFirst) {
  const std::vector<BitFrame> copies = {BitFrame::parse("101"), BitFrame::parse("011")};
  wire::LinkFrame f;
  pack_copies(copies.data(), 2, f);
  EXPECT_EQ(f.copies, 2);
  EXPECT_EQ(f.bit_length, 3);
  ASSERT_EQ(f.bits.size(), 1U);
  EXPECT_EQ(f.bits[0], 0b10101100);  // 101 011, zero-padded
}

TEST(LinkWire, UnpackRestoresEveryCopy) {
  for (int bits : {96, 88, 7, 130, 528, 1500}) {  // 528: the largest paper frame the config allows; 1500: past a frame's inline words
    const auto copies = random_copies(9, bits, static_cast<uint64_t>(bits));
    wire::LinkFrame f;
    pack_copies(copies.data(), 9, f);
    std::vector<BitFrame> back;
    ASSERT_EQ(unpack_copies(f, bits, back), "");
    for (int c = 0; c < 9; ++c) EXPECT_EQ(back[static_cast<size_t>(c)], copies[static_cast<size_t>(c)]) << c;
  }
}

TEST(LinkWire, UnpackNamesTheFieldThatIsWrong) {
  const auto copies = random_copies(3, 96, 1);
  wire::LinkFrame f;
  pack_copies(copies.data(), 3, f);
  std::vector<BitFrame> out;
  EXPECT_EQ(unpack_copies(f, 88, out), "bit_length 96, expected 88");
  wire::LinkFrame none = f;
  none.copies = 0;
  EXPECT_EQ(unpack_copies(none, 96, out), "copies 0, expected 1 to 63");
  wire::LinkFrame many = f;
  many.copies = 200;
  EXPECT_EQ(unpack_copies(many, 96, out), "copies 200, expected 1 to 63");
  wire::LinkFrame huge = f;
  huge.bit_length = 11777;  // found by the fuzzer: a length the bytes do not back
  EXPECT_EQ(unpack_copies(huge, 11777, out), "bits holds 36 bytes, 3 copies of 11777 bits need 4417");
  wire::LinkFrame short_bits = f;
  short_bits.bits.pop_back();
  EXPECT_EQ(unpack_copies(short_bits, 96, out), "bits holds 35 bytes, 3 copies of 96 bits need 36");
}

TEST(LinkWire, ErasureMasksTravelBesideTheBits) {
  const auto copies = random_copies(4, 96, 5);
  const auto masks = random_copies(4, 96, 6);
  wire::LinkFrame f;
  pack_copies(copies.data(), 4, f, masks.data());
  ASSERT_EQ(f.erased.size(), f.bits.size());
  std::vector<BitFrame> back, erased;
  ASSERT_EQ(unpack_copies(f, 96, back, &erased), "");
  for (int c = 0; c < 4; ++c) EXPECT_EQ(erased[static_cast<size_t>(c)], masks[static_cast<size_t>(c)]) << c;
  pack_copies(copies.data(), 4, f);  // no masks: none on the wire, none unpacked
  EXPECT_TRUE(f.erased.empty());
  ASSERT_EQ(unpack_copies(f, 96, back, &erased), "");
  EXPECT_TRUE(erased.empty());
  wire::LinkFrame bad = f;
  bad.erased.assign(3, 0);
  EXPECT_EQ(unpack_copies(bad, 96, back, &erased), "erased holds 3 bytes, bits 48");
}

}  // namespace
}  // namespace gs
