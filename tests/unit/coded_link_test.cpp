#include "gs/link/coded_link.h"

#include <gtest/gtest.h>

#include "gs/scout/coded_receiver.h"

#include <vector>

namespace gs {
namespace {

const CompactLayout kFindingTreat = CompactLayout::of(WorldSpec::finding_treat());
const Fields kState{0, 1, 2, 3, 4, 4, 1, 0, 3, 3};

// Votes from a clean reception of `copies` blocks, decoded back to the state.
bool round_trip(int copies, const std::vector<BitFrame>* erased = nullptr) {
  CodedLink link(kFindingTreat, 96, 10);
  BitFrame coded, message;
  link.codeword(kState, 2, coded);
  std::vector<BitFrame> blocks(static_cast<size_t>(copies));
  link.spread(coded, copies, blocks.data());
  std::vector<int> soft(static_cast<size_t>(link.coded_bits()), 0);
  link.gather(blocks.data(), erased ? erased->data() : nullptr, copies, soft.data());
  ViterbiDecoder decoder(kFindingTreat.frame_bits());
  decoder.decode(soft.data(), message);
  CompactState state;
  return decode_compact(kFindingTreat, message, state) && state.fields == kState && state.items_in_play == 2;
}

TEST(CodedLink, FindingTreatsCodewordIs330BitsIn96BitBlocks) {
  CodedLink link(kFindingTreat, 96, 10);
  EXPECT_EQ(link.coded_bits(), 330);
  BitFrame coded;
  link.codeword(kState, 2, coded);
  std::vector<BitFrame> blocks(10);
  link.spread(coded, 10, blocks.data());
  for (const auto& b : blocks) EXPECT_EQ(b.size(), 96);
}

TEST(CodedLink, EveryBlockCountFromOneToTenDecodesACleanFrame) {
  // One block (96 of 330 coded bits: punctured at rate 41/96) still carries the state.
  for (int v = 1; v <= 10; ++v) EXPECT_TRUE(round_trip(v)) << v << " blocks";
}

TEST(CodedLink, ErasedBitsGiveNoVote) {
  // Half of every block erased, and the erased bits inverted: ignored, they cannot hurt.
  CodedLink link(kFindingTreat, 96, 10);
  BitFrame coded;
  link.codeword(kState, 2, coded);
  std::vector<BitFrame> blocks(10), erased(10);
  link.spread(coded, 10, blocks.data());
  for (int c = 0; c < 10; ++c) {
    erased[static_cast<size_t>(c)].reset(96);
    for (int i = c % 2; i < 96; i += 2) {
      erased[static_cast<size_t>(c)].flip(i);
      blocks[static_cast<size_t>(c)].flip(i);
    }
  }
  std::vector<int> with_marks(330, 0), without(330, 0);
  link.gather(blocks.data(), erased.data(), 10, with_marks.data());
  link.gather(blocks.data(), nullptr, 10, without.data());
  int agree = 0, votes = 0;
  for (int j = 0; j < 330; ++j) {
    votes += std::abs(with_marks[static_cast<size_t>(j)]);
    agree += (with_marks[static_cast<size_t>(j)] > 0) == coded.bit(j) && with_marks[static_cast<size_t>(j)] != 0 ? 1 : 0;
  }
  EXPECT_EQ(votes, 480);          // only the kept half voted
  EXPECT_EQ(agree, 330);          // and each coded bit's votes all point the right way
  EXPECT_NE(with_marks, without);  // read as bits, the inverted half would have voted against
}

TEST(CodedLink, RefusesBlocksOfTheWrongSizeOrCount) {
  CodedLink link(kFindingTreat, 96, 10);
  std::vector<BitFrame> blocks(11);
  for (auto& b : blocks) b.reset(96);
  std::vector<int> soft(330, 0);
  EXPECT_THROW(link.gather(blocks.data(), nullptr, 11, soft.data()), std::invalid_argument);
  blocks[0].reset(95);
  EXPECT_THROW(link.gather(blocks.data(), nullptr, 1, soft.data()), std::invalid_argument);
  EXPECT_THROW(CodedLink(kFindingTreat, 0, 10), std::invalid_argument);
  EXPECT_THROW(CodedLink(kFindingTreat, 96, 0), std::invalid_argument);
}

TEST(CodedLink, ABigWorldsBudgetCrossesInOneStep) {
  // 7x7, 3 scouts, 3 treats: 7 cells of 6 bits and the CRC, 58 bits, coded to 432;
  // its paper frame is 16 bytes, so the budget is 10 blocks of 128 bits (1,280:
  // past a BitFrame's inline words). Ten blocks, each with 30 flips, still decode.
  const WorldSpec world{Scenario::FindingTreat, 7, 3, 3, {}};
  const CompactLayout layout = CompactLayout::of(world);
  const Fields state{3, 3, 0, 0, 6, 6, 2, 5, 1, 1, 4, 0, 6, 2};
  CodedLink link(layout, 128, 10);
  EXPECT_EQ(link.coded_bits(), 432);
  BitFrame coded, message;
  link.codeword(state, 3, coded);
  std::vector<BitFrame> blocks(10);
  link.spread(coded, 10, blocks.data());
  for (int c = 0; c < 10; ++c)
    for (int i = 0; i < 30; ++i) blocks[static_cast<size_t>(c)].flip((i * 37 + c * 11) % 128);
  std::vector<int> soft(432, 0);
  link.gather(blocks.data(), nullptr, 10, soft.data());
  ViterbiDecoder decoder(layout.frame_bits());
  decoder.decode(soft.data(), message);
  CompactState decoded;
  ASSERT_TRUE(decode_compact(layout, message, decoded));
  EXPECT_EQ(decoded.fields, state);
  EXPECT_EQ(decoded.items_in_play, 3);
}

TEST(CodedReceiver, ActsOnAFrameThatDecodesAndRecoversOneThatDoesNot) {
  const WorldSpec world = WorldSpec::finding_treat();
  CodedLink link(kFindingTreat, 96, 10);
  CodedReceiver rx(world, 0, link, RecovererParams{});
  rx.begin_episode(0);
  BitFrame coded;
  link.codeword(kState, 2, coded);
  std::vector<BitFrame> blocks(5);
  link.spread(coded, 5, blocks.data());
  EXPECT_TRUE(rx.receive(blocks.data(), nullptr, 5));
  ASSERT_NE(rx.observation(), nullptr);
  EXPECT_EQ(*rx.observation(), kState);
  rx.acted(Action::Stay);
  // Every bit inverted: the decode fails its CRC; the recoverer keeps the anchors
  // (guide, treats) and replays this scout's own cell from the last good step.
  for (auto& b : blocks)
    for (int i = 0; i < 96; ++i) b.flip(i);
  EXPECT_FALSE(rx.receive(blocks.data(), nullptr, 5));
  const Fields* recovered = rx.observation();
  ASSERT_NE(recovered, nullptr);
  EXPECT_EQ((*recovered)[0], kState[0]);
  EXPECT_EQ((*recovered)[1], kState[1]);
  EXPECT_EQ((*recovered)[2], kState[2]);  // scout 1 stayed: still at (2, 3)
  EXPECT_EQ((*recovered)[3], kState[3]);
}

// Why interleaving matters: one burst of errors in a frame of 4 blocks (384 channel
// bits, about one vote per coded bit). In order, the burst inverts a run of
// neighbouring coded bits, a few trellis steps' worth, and the decode fails;
// interleaved, the same burst lands on coded bits far apart and the decode holds.
bool survives_burst(bool interleave, int start, int length) {
  CodedLink link(kFindingTreat, 96, 10, interleave);
  BitFrame coded, message;
  link.codeword(kState, 2, coded);
  std::vector<BitFrame> blocks(4);
  link.spread(coded, 4, blocks.data());
  for (int i = start; i < start + length; ++i) blocks[static_cast<size_t>(i / 96)].flip(i % 96);
  std::vector<int> soft(static_cast<size_t>(link.coded_bits()), 0);
  link.gather(blocks.data(), nullptr, 4, soft.data());
  ViterbiDecoder decoder(kFindingTreat.frame_bits());
  decoder.decode(soft.data(), message);
  CompactState state;
  return decode_compact(kFindingTreat, message, state) && state.fields == kState;
}

TEST(CodedLink, InterleavingIsWhatSavesAFrameFromABurst) {
  // Bursts of 60 to 100 bits anywhere in the frame: interleaved, every one is
  // corrected; in order, at most a quarter (at 60) and then almost none.
  for (int length : {60, 80, 100}) {
    int plain = 0, interleaved = 0, n = 0;
    for (int start = 0; start + length <= 384; start += 8, ++n) {
      plain += survives_burst(false, start, length) ? 1 : 0;
      interleaved += survives_burst(true, start, length) ? 1 : 0;
    }
    EXPECT_EQ(interleaved, n) << "burst of " << length;
    EXPECT_LE(4 * plain, n) << "burst of " << length;
  }
}

}  // namespace
}  // namespace gs
