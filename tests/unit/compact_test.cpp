#include "gs/link/compact.h"

#include <gtest/gtest.h>

#include "gs/link/crc.h"

namespace gs {
namespace {

const CompactLayout kFindingTreat = CompactLayout::of(WorldSpec::finding_treat());

TEST(CompactLayout, FindingTreatIs25BitsOfStateAndA16BitCheck) {
  EXPECT_EQ(kFindingTreat.cell_bits(), 5);  // 26 codes: 25 cells and "no item"
  EXPECT_EQ(kFindingTreat.payload_bits(), 25);
  EXPECT_EQ(kFindingTreat.frame_bits(), 41);
  EXPECT_EQ(CompactLayout::of(WorldSpec::spread()).cell_bits(), 4);  // 10 codes
  EXPECT_EQ(CompactLayout::of(WorldSpec::spread()).frame_bits(), 36);
  EXPECT_EQ((CompactLayout{4, 1, 1}.cell_bits()), 5);  // 17 codes need 5 bits
}

TEST(CompactFrame, EncodesOneIndexPerEntityMostSignificantFirst) {
  // guide (0,1) scouts (2,3) (4,4), treats (1,0) and, eaten, the zero-filled tail.
  const Fields obs{0, 1, 2, 3, 4, 4, 1, 0, 0, 0};
  BitFrame frame;
  encode_compact(kFindingTreat, obs, 1, frame);
  ASSERT_EQ(frame.size(), 41);
  EXPECT_EQ(frame.read(0, 5), 1U);    // 0*5+1
  EXPECT_EQ(frame.read(5, 5), 13U);   // 2*5+3
  EXPECT_EQ(frame.read(10, 5), 24U);  // 4*5+4
  EXPECT_EQ(frame.read(15, 5), 5U);   // 1*5+0
  EXPECT_EQ(frame.read(20, 5), 25U);  // no item
  CompactState back;
  ASSERT_TRUE(decode_compact(kFindingTreat, frame, back));
  EXPECT_EQ(back.fields, obs);
  EXPECT_EQ(back.items_in_play, 1);
}

TEST(CompactFrame, RejectsAFlippedBitAndFramesNoGuideSends) {
  const Fields obs{0, 1, 2, 3, 4, 4, 1, 0, 3, 3};
  BitFrame frame;
  encode_compact(kFindingTreat, obs, 2, frame);
  CompactState out;
  for (int i = 0; i < frame.size(); ++i) {
    BitFrame hit = frame;
    hit.flip(i);
    EXPECT_FALSE(decode_compact(kFindingTreat, hit, out)) << "bit " << i;
  }
  // A guide that is "no item" can pass the CRC but is refused.
  BitFrame bogus;
  bogus.append(25, 5);
  bogus.append(13, 5);
  bogus.append(24, 5);
  bogus.append(5, 5);
  bogus.append(6, 5);
  BitFrame framed = bogus;
  framed.append(crc16_bits(bogus, 0, bogus.size()), 16);
  EXPECT_FALSE(decode_compact(kFindingTreat, framed, out));
}

TEST(CompactFrame, RefusesFieldsOfTheWrongShape) {
  BitFrame frame;
  EXPECT_THROW(encode_compact(kFindingTreat, Fields(8, 0), 2, frame), std::invalid_argument);
  EXPECT_THROW(encode_compact(kFindingTreat, Fields(10, 0), 3, frame), std::invalid_argument);
  CompactState out;
  EXPECT_THROW(decode_compact(kFindingTreat, BitFrame::parse("0101"), out), std::invalid_argument);
}

TEST(CompactFrame, ATrackingFrameCarriesTheScoutsOnly) {
  const CompactLayout tracking = CompactLayout::tracking(WorldSpec::finding_treat());
  EXPECT_EQ(tracking.frame_bits(), 26);  // 2 scouts x 5 bits + CRC-16
  const Fields obs{0, 1, 2, 3, 4, 4, 1, 0, 3, 3};
  BitFrame frame;
  encode_compact(tracking, obs, 2, frame);
  EXPECT_EQ(frame.read(0, 5), 13U);
  EXPECT_EQ(frame.read(5, 5), 24U);
  CompactState back;
  ASSERT_TRUE(decode_compact(tracking, frame, back));
  EXPECT_EQ(back.fields, (Fields{0, 0, 2, 3, 4, 4, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace gs
