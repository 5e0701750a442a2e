#include "gs/link/codec.h"

#include <gtest/gtest.h>

#include "gs/link/crc.h"

namespace gs {
namespace {

const FrameLayout kFindingTreatCrc{WorldSpec::finding_treat().field_count(), Check::Crc8};

TEST(FrameLayout, FindingTreatFrameIs96Bits) {
  EXPECT_EQ(kFindingTreatCrc.fields, 10);
  EXPECT_EQ(kFindingTreatCrc.payload_bits(), 88);
  EXPECT_EQ(kFindingTreatCrc.frame_bits(), 96);
  EXPECT_EQ((FrameLayout{WorldSpec::spread().field_count(), Check::None}.frame_bits()), 88);
}

TEST(EncodeFrame, WritesOneBytePerCoordinateThenRewardThenCrc) {
  const Fields fields = {0, 0, 1, 2, 3, 4, 2, 2, 4, 4};
  BitFrame frame;
  encode_frame(kFindingTreatCrc, fields, -5, frame);
  const uint8_t payload[11] = {0, 0, 1, 2, 3, 4, 2, 2, 4, 4, 0xFB};
  std::string expected;
  for (uint8_t byte : payload)
    for (int b = 7; b >= 0; --b) expected += ((byte >> b) & 1) ? '1' : '0';
  const uint8_t crc = crc8(payload, 11);
  for (int b = 7; b >= 0; --b) expected += ((crc >> b) & 1) ? '1' : '0';
  EXPECT_EQ(frame.to_string(), expected);
  EXPECT_EQ(frame.read(16, 8), 1U);     // scout 1's row
  EXPECT_EQ(frame.read(80, 8), 0xFBU);  // reward -5, two's complement
}

TEST(EncodeFrame, SaturatesRewardsOutsideASignedByte) {
  EXPECT_EQ(wire_reward(200), 127);
  EXPECT_EQ(wire_reward(-300), -128);
  EXPECT_EQ(wire_reward(-61), -61);
}

class FrameRoundTrip : public ::testing::TestWithParam<Check> {};

TEST_P(FrameRoundTrip, DecodeReturnsWhatWasEncoded) {
  const FrameLayout layout{10, GetParam()};
  const Fields fields = {4, 0, 1, 1, 0, 3, 2, 4, 0, 0};
  for (int reward : {-128, -61, -5, 0, 9, 99, 127}) {
    BitFrame frame;
    encode_frame(layout, fields, reward, frame);
    Message m;
    decode_frame(layout, frame, m);
    EXPECT_EQ(m.fields, fields);
    EXPECT_EQ(m.reward, reward);
    EXPECT_EQ(m.verdict, GetParam() == Check::None ? Verdict::Unchecked : Verdict::Passed);
  }
}

class FrameCheck : public ::testing::TestWithParam<Check> {};

TEST_P(FrameCheck, AnySingleFlippedBitFailsTheCheck) {
  const FrameLayout layout{10, GetParam()};
  BitFrame frame;
  encode_frame(layout, {4, 0, 1, 1, 0, 3, 2, 4, 0, 0}, -5, frame);
  for (int i = 0; i < layout.frame_bits(); ++i) {
    BitFrame bad = frame;
    bad.flip(i);
    Message m;
    decode_frame(layout, bad, m);
    EXPECT_EQ(m.verdict, Verdict::Failed) << "bit " << i;
  }
}

std::string check_label(const ::testing::TestParamInfo<Check>& p) { return check_name(p.param); }

INSTANTIATE_TEST_SUITE_P(AllChecks, FrameRoundTrip, ::testing::Values(Check::None, Check::Crc8, Check::SumComplement),
                         check_label);
INSTANTIATE_TEST_SUITE_P(RealChecks, FrameCheck, ::testing::Values(Check::Crc8, Check::SumComplement), check_label);

TEST(DecodeFrame, RejectsAFrameOfTheWrongLengthNamingBothLengths) {
  BitFrame frame = BitFrame::parse("0101");
  Message m;
  try {
    decode_frame(kFindingTreatCrc, frame, m);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "frame has 4 bits; this layout needs 96 (10 coordinates, reward, crc8)");
  }
}

TEST(EncodeFrame, RejectsTheWrongNumberOfFields) {
  BitFrame frame;
  EXPECT_THROW(encode_frame(kFindingTreatCrc, {1, 2, 3}, 0, frame), std::invalid_argument);
}

TEST(ParseCheck, KnowsEveryCheckByName) {
  Check c{};
  EXPECT_TRUE(parse_check("checksum", c));
  EXPECT_EQ(c, Check::SumComplement);
  EXPECT_FALSE(parse_check("crc16", c));
}

}  // namespace
}  // namespace gs
