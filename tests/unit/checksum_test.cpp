#include "gs/link/checksum.h"

#include <gtest/gtest.h>

#include "gs/link/crc.h"

namespace gs {
namespace {

TEST(SumComplement, ReportsExampleSumsToZero) {
  const uint8_t data[2] = {0b00001111, 0b11110000};
  EXPECT_EQ(sum_complement8(data, 2), 0x00);
  EXPECT_TRUE(sum_complement8_ok(data, 2, 0x00));
}

TEST(SumComplement, MissesTheSameBitFlippedInBothBytes) {
  // §6.1.2's blind spot: 00001111 11110000 -> 10001111 01110000 still passes.
  const uint8_t received[2] = {0b10001111, 0b01110000};
  EXPECT_TRUE(sum_complement8_ok(received, 2, 0x00));
}

TEST(SumComplement, CrcCatchesWhatTheChecksumMisses) {
  const uint8_t sent[2] = {0b00001111, 0b11110000};
  const uint8_t received[2] = {0b10001111, 0b01110000};
  EXPECT_NE(crc8(sent, 2), crc8(received, 2));
}

TEST(SumComplement, CarriesEndAround) {
  // 0xFF + 0x02 = 0x101 -> 0x01 + 0x01 = 0x02; complement 0xFD.
  const uint8_t data[2] = {0xFF, 0x02};
  EXPECT_EQ(sum_complement8(data, 2), 0xFD);
  EXPECT_TRUE(sum_complement8_ok(data, 2, 0xFD));
  EXPECT_FALSE(sum_complement8_ok(data, 2, 0xFC));
}

TEST(SumComplement, DetectsASingleFlippedBit) {
  uint8_t data[3] = {0x12, 0x34, 0x56};
  const uint8_t sum = sum_complement8(data, 3);
  data[1] ^= 0x08;
  EXPECT_FALSE(sum_complement8_ok(data, 3, sum));
}

}  // namespace
}  // namespace gs
