#include "gs/link/crc.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "gs/base/rng.h"

namespace gs {
namespace {

TEST(Crc8, CheckValueOf123456789IsF4) {
  const char* text = "123456789";
  EXPECT_EQ(crc8(reinterpret_cast<const uint8_t*>(text), std::strlen(text)), 0xF4);
}

TEST(Crc8, EmptyInputIsZero) { EXPECT_EQ(crc8(nullptr, 0), 0x00); }

TEST(CrcRemainder, ReproducesTheReportsWorkedExample) {
  // §6.1.2: divisor 1110 (x^3 + x^2 + x) on message 110100 leaves 010 ...
  EXPECT_EQ(crc_remainder("110100", 0b1110, 3), 0b010U);
}

TEST(CrcRemainder, MessageFollowedByItsRemainderDividesExactly) {
  // ... and the receiver's check on 110100 010 leaves 000. Appending the remainder
  // is the same as dividing 110100010 without the padding step:
  // remainder(110100010 · x^3) = 0 iff remainder(110100010) = 0.
  EXPECT_EQ(crc_remainder("110100010", 0b1110, 3), 0U);
  EXPECT_NE(crc_remainder("110100011", 0b1110, 3), 0U);
}

TEST(CrcRemainder, AgreesWithTableDrivenCrc8OnRandomBytes) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    uint8_t bytes[16];
    std::string bits;
    const int n = 1 + static_cast<int>(rng.uniform(16));
    for (int i = 0; i < n; ++i) {
      bytes[i] = static_cast<uint8_t>(rng.next());
      for (int b = 7; b >= 0; --b) bits += ((bytes[i] >> b) & 1) ? '1' : '0';
    }
    ASSERT_EQ(crc_remainder(bits, 0x107, 8), crc8(bytes, static_cast<size_t>(n))) << "trial " << trial;
  }
}

TEST(CrcRemainder, RejectsADivisorWithoutItsLeadingTerm) {
  EXPECT_THROW(crc_remainder("1010", 0b0110, 3), std::invalid_argument);
  EXPECT_THROW(crc_remainder("10a0", 0b1110, 3), std::invalid_argument);
}

TEST(Crc8, DetectsEverySingleAndDoubleBitErrorInAFindingTreatPayload) {
  uint8_t payload[11] = {0, 0, 1, 2, 3, 4, 2, 2, 4, 4, 0xFB};
  const uint8_t good = crc8(payload, sizeof payload);
  for (int i = 0; i < 88; ++i) {
    payload[i / 8] ^= static_cast<uint8_t>(0x80 >> (i % 8));
    EXPECT_NE(crc8(payload, sizeof payload), good) << "bit " << i;
    for (int j = i + 1; j < 88; ++j) {
      payload[j / 8] ^= static_cast<uint8_t>(0x80 >> (j % 8));
      ASSERT_NE(crc8(payload, sizeof payload), good) << "bits " << i << ", " << j;
      payload[j / 8] ^= static_cast<uint8_t>(0x80 >> (j % 8));
    }
    payload[i / 8] ^= static_cast<uint8_t>(0x80 >> (i % 8));
  }
}

TEST(Crc16, CheckValueOf123456789Is29B1) {
  const char* text = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const uint8_t*>(text), std::strlen(text)), 0x29B1);
}

TEST(Crc16, OverBitsAgreesWithBytesAndStartsAnywhere) {
  const char* text = "123456789";
  BitFrame frame;
  frame.append(0b101, 3);  // a 3-bit prefix the CRC must skip
  for (const char* c = text; *c; ++c) frame.append(static_cast<uint8_t>(*c), 8);
  EXPECT_EQ(crc16_bits(frame, 3, 72), 0x29B1);
  EXPECT_EQ(crc16_bits(frame, 0, 0), 0xFFFF);  // the initial value, nothing shifted in
}

TEST(Crc16, DetectsEveryBurstOfUpTo16Bits) {
  BitFrame frame;
  for (int i = 0; i < 5; ++i) frame.append(0x3A5C, 16);
  const uint16_t clean = crc16_bits(frame, 0, frame.size());
  for (int length = 1; length <= 16; ++length)
    for (int start = 0; start + length <= frame.size(); ++start) {
      BitFrame hit = frame;
      hit.flip(start);  // a burst starts and ends with an error
      if (length > 1) hit.flip(start + length - 1);
      EXPECT_NE(crc16_bits(hit, 0, hit.size()), clean) << "burst of " << length << " at " << start;
    }
}

}  // namespace
}  // namespace gs
