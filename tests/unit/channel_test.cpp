#include "gs/link/channel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "gs/base/rng.h"

namespace gs {
namespace {

BitFrame zeros(int nbits) {
  BitFrame f;
  f.reset(nbits);
  return f;
}

// Flips observed over `frames` copies of a 96-bit frame.
long count_flips(const BinarySymmetricChannel& bsc, int frames) {
  long flips = 0;
  for (int c = 0; c < frames; ++c) {
    BitFrame f = zeros(96);
    const int n = bsc.apply({11, 0, static_cast<uint64_t>(c), 1, 0}, f);
    EXPECT_EQ(n, popcount_diff(f, zeros(96)));
    flips += n;
  }
  return flips;
}

TEST(BinarySymmetricChannel, AtZeroNeverFlips) {
  EXPECT_EQ(count_flips(BinarySymmetricChannel(0.0), 2000), 0);
}

// The flip count is Binomial(n, p); allow 5 standard deviations.
void expect_rate(double p) {
  const int frames = 4000;
  const double n = 96.0 * frames;
  const long flips = count_flips(BinarySymmetricChannel(p), frames);
  const double sd = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(static_cast<double>(flips), n * p, 5 * sd) << "p = " << p;
}

TEST(BinarySymmetricChannel, AtHalfFlipsHalfTheBits) { expect_rate(0.5); }
TEST(BinarySymmetricChannel, FlipsAtTheRequestedRate) {
  for (double p : {0.001, 0.01, 0.1, 0.2, 0.3, 0.4}) expect_rate(p);
}

TEST(BinarySymmetricChannel, FlipsAreIndependentOfBitPosition) {
  // Every one of the 96 positions flips at about p (catches lane or word bias).
  const BinarySymmetricChannel bsc(0.3);
  std::vector<int> per_bit(96, 0);
  const int frames = 20000;
  for (int c = 0; c < frames; ++c) {
    BitFrame f = zeros(96);
    bsc.apply({5, 1, 2, 3, static_cast<uint32_t>(c)}, f);
    for (int i = 0; i < 96; ++i) per_bit[static_cast<size_t>(i)] += f.bit(i) ? 1 : 0;
  }
  const double sd = std::sqrt(frames * 0.3 * 0.7);
  for (int i = 0; i < 96; ++i) EXPECT_NEAR(per_bit[static_cast<size_t>(i)], frames * 0.3, 5.5 * sd) << "bit " << i;
}

TEST(BinarySymmetricChannel, NoiseDependsOnlyOnTheKeyNotOnCallOrder) {
  const BinarySymmetricChannel bsc(0.2);
  std::vector<NoiseKey> keys;
  for (uint64_t ep = 0; ep < 3; ++ep)
    for (uint64_t step = 0; step < 4; ++step)
      for (uint32_t rx = 1; rx <= 2; ++rx)
        for (uint32_t copy = 0; copy < 5; ++copy) keys.push_back({42, ep, step, rx, copy});
  auto run = [&](const std::vector<NoiseKey>& order) {
    std::map<std::tuple<uint64_t, uint64_t, uint32_t, uint32_t>, std::string> out;
    for (const auto& k : order) {
      BitFrame f = BitFrame::parse(std::string(96, '0'));
      bsc.apply(k, f);
      out[{k.episode, k.step, k.receiver, k.copy}] = f.to_string();
    }
    return out;
  };
  const auto forward = run(keys);
  std::vector<NoiseKey> shuffled = keys;
  std::reverse(shuffled.begin(), shuffled.end());
  Rng rng(9);
  for (size_t i = shuffled.size() - 1; i > 0; --i) std::swap(shuffled[i], shuffled[rng.uniform(static_cast<uint32_t>(i + 1))]);
  EXPECT_EQ(run(shuffled), forward);
  // ... and distinct keys give distinct patterns.
  EXPECT_NE(forward.at({0, 0, 1, 0}), forward.at({0, 0, 2, 0}));
  EXPECT_NE(forward.at({0, 0, 1, 0}), forward.at({0, 0, 1, 1}));
}

TEST(BinarySymmetricChannel, ABitsFateDoesNotDependOnTheFrameLength) {
  // Bit i of a copy flips or not by (key, i) alone: a longer frame shares its prefix.
  const BinarySymmetricChannel bsc(0.25);
  BitFrame shorter = zeros(70);
  BitFrame longer = zeros(200);
  const NoiseKey key{1, 2, 3, 4, 5};
  bsc.apply(key, shorter);
  bsc.apply(key, longer);
  for (int i = 0; i < 70; ++i) ASSERT_EQ(shorter.bit(i), longer.bit(i)) << i;
}

TEST(BinarySymmetricChannel, NeverTouchesBitsPastTheEndOfTheFrame) {
  const BinarySymmetricChannel bsc(0.5);
  BitFrame f = zeros(65);
  bsc.apply({1, 1, 1, 1, 1}, f);
  EXPECT_EQ(f.word(1) & ~f.word_mask(1), 0U);
}

TEST(BinarySymmetricChannel, RejectsPOutsideZeroToHalf) {
  EXPECT_THROW(BinarySymmetricChannel(-0.01), std::invalid_argument);
  EXPECT_THROW(BinarySymmetricChannel(0.51), std::invalid_argument);
  EXPECT_THROW(BinarySymmetricChannel(std::nan("")), std::invalid_argument);
  EXPECT_EQ(BinarySymmetricChannel(0.1).describe(), "bsc(p=0.1)");
}

}  // namespace
}  // namespace gs
