#include "gs/link/convolutional.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "gs/base/rng.h"

namespace gs {
namespace {

int weight(const BitFrame& f) {
  int w = 0;
  for (int i = 0; i < f.size(); ++i) w += f.bit(i) ? 1 : 0;
  return w;
}

BitFrame random_message(Rng& rng, int bits) {
  BitFrame m;
  for (int i = 0; i < bits; ++i) m.append(rng.next() >> 63, 1);
  return m;
}

// One vote per coded bit of the message's codeword, all of them right.
std::vector<int> clean_votes(const BitFrame& message) {
  BitFrame coded;
  ConvolutionalCode::encode(message, coded);
  std::vector<int> soft(static_cast<size_t>(coded.size()));
  for (int i = 0; i < coded.size(); ++i) soft[static_cast<size_t>(i)] = coded.bit(i) ? 1 : -1;
  return soft;
}

TEST(ConvolutionalCode, CodedLengthCountsTheTail) {
  EXPECT_EQ(ConvolutionalCode::coded_bits(41), 330);  // (41 + 14) * 6
  BitFrame m = BitFrame::parse("1"), c;
  ConvolutionalCode::encode(m, c);
  EXPECT_EQ(c.size(), 90);
}

TEST(ConvolutionalCode, FreeDistanceIs56) {
  // A linear code's distance is its lightest nonzero codeword. Every message of up
  // to 12 bits (the lightest paths are short): none weighs less than 56, one does.
  int lightest = 1 << 30;
  for (uint32_t value = 1; value < (1U << 12); ++value) {
    BitFrame m, c;
    m.append(value, 12);
    ConvolutionalCode::encode(m, c);
    lightest = std::min(lightest, weight(c));
  }
  EXPECT_EQ(lightest, 56);  // the Cassini code's published free distance, not the constant it is checked against
  EXPECT_EQ(ConvolutionalCode::kFreeDistance, 56);
}

TEST(ViterbiDecoder, CorrectsAny27ErrorsInAHardCodeword) {
  // Free distance 56: maximum-likelihood decoding corrects every pattern of
  // floor((56 - 1) / 2) = 27 errors.
  Rng rng(11);
  ViterbiDecoder decoder(41);
  for (int trial = 0; trial < 40; ++trial) {
    const BitFrame message = random_message(rng, 41);
    BitFrame decoded;
    std::vector<int> soft = clean_votes(message);
    std::vector<int> positions(soft.size());
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = static_cast<int>(i);
    for (int e = 0; e < 27; ++e) {  // 27 distinct positions, clustered or not
      const size_t j = e + rng.uniform(static_cast<uint32_t>(positions.size() - e));
      std::swap(positions[static_cast<size_t>(e)], positions[j]);
      soft[static_cast<size_t>(positions[static_cast<size_t>(e)])] *= -1;
    }
    decoder.decode(soft.data(), decoded);
    EXPECT_EQ(decoded, message) << "trial " << trial;
  }
}

TEST(ViterbiDecoder, SoftVotesSummedOverFramesOutweighABadFrame) {
  Rng rng(3);
  const BitFrame message = random_message(rng, 36);
  BitFrame decoded;
  std::vector<int> soft = clean_votes(message);
  for (int& s : soft) s *= 3;  // three clean repetitions ...
  for (size_t i = 0; i < soft.size(); i += 2) soft[i] -= 2 * (soft[i] > 0 ? 1 : -1);  // ... and a frame half wrong
  ViterbiDecoder decoder(36);
  decoder.decode(soft.data(), decoded);
  EXPECT_EQ(decoded, message);
}

TEST(ViterbiDecoder, RefusesAnAbsurdLength) {
  EXPECT_THROW(ViterbiDecoder(0), std::invalid_argument);
  EXPECT_THROW(ViterbiDecoder(-1), std::invalid_argument);
}

TEST(ViterbiDecoder, VotesThatAgreeWithACodewordGiveItsMessageWhateverAbstains) {
  // Clean votes with abstentions (zero votes: ties, erasures, punctured bits) on any
  // bit but the first of each step; and the same with one vote turned against the
  // codeword, so the trellis, not the shortcut, must answer, and still right.
  Rng rng(21);
  ViterbiDecoder decoder(41);
  for (int trial = 0; trial < 30; ++trial) {
    const BitFrame message = random_message(rng, 41);
    BitFrame decoded;
    std::vector<int> soft = clean_votes(message);
    for (size_t i = 0; i < soft.size(); ++i)
      if (i % 6 != 0 && rng.uniform(3) == 0) soft[i] = 0;
    decoder.decode(soft.data(), decoded);
    EXPECT_EQ(decoded, message) << trial;
    soft[static_cast<size_t>(6 * rng.uniform(41))] *= -1;
    decoder.decode(soft.data(), decoded);
    EXPECT_EQ(decoded, message) << trial << " (one vote against)";
  }
}

}  // namespace
}  // namespace gs
