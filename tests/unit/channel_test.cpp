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

double flip_rate(const ChannelModel& channel, int frames, int bits, std::vector<int>* runs = nullptr) {
  long flips = 0;
  int run = 0;
  for (int c = 0; c < frames; ++c) {
    BitFrame f = zeros(bits);
    flips += channel.apply({21, static_cast<uint64_t>(c / 7), static_cast<uint64_t>(c % 7), 1, 0}, f);
    for (int i = 0; i < bits; ++i) {
      if (f.bit(i)) {
        ++run;
      } else if (run) {
        if (runs) runs->push_back(run);
        run = 0;
      }
    }
  }
  return static_cast<double>(flips) / (static_cast<double>(frames) * bits);
}

TEST(GilbertElliottChannel, FlipsAtTheMeanRateInBursts) {
  for (double p : {0.05, 0.2, 0.4}) {
    std::vector<int> ge_runs, bsc_runs;
    const double rate = flip_rate(GilbertElliottChannel(p, 32), 4000, 960, &ge_runs);
    EXPECT_NEAR(rate, p, 0.1 * p + 0.003) << p;
    EXPECT_NEAR(flip_rate(BinarySymmetricChannel(p), 1000, 960, &bsc_runs), p, 0.01);
    // Runs of flipped bits: a bad spell flips half its bits, so flips cluster where a
    // BSC at the same rate scatters them; in particular runs of 6+ are far commoner.
    auto long_runs = [](const std::vector<int>& runs) {
      return std::count_if(runs.begin(), runs.end(), [](int r) { return r >= 6; });
    };
    if (p < 0.3) {
      EXPECT_GT(long_runs(ge_runs), 4 * long_runs(bsc_runs) + 10) << p;
    }
  }
}

TEST(GilbertElliottChannel, DependsOnlyOnTheKey) {
  const GilbertElliottChannel ge(0.2, 16);
  BitFrame a = zeros(960), b = zeros(960), c = zeros(960);
  ge.apply({3, 4, 5, 1, 0}, a);
  ge.apply({3, 4, 5, 2, 0}, c);  // another receiver
  ge.apply({3, 4, 5, 1, 0}, b);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(GilbertElliottChannel, RefusesABurstTooShort) {
  EXPECT_THROW(GilbertElliottChannel(0.4, 3.9), std::invalid_argument);  // bad 80%: spells >= 4 bits
  EXPECT_NO_THROW(GilbertElliottChannel(0.4, 4));
  EXPECT_THROW(GilbertElliottChannel(0.2, 0.5), std::invalid_argument);
}

TEST(FadingChannel, PDriftsSlowlyAroundItsMeanWithinTheDepth) {
  const FadingChannel fading(0.2, 0.1, 50);
  double sum = 0, lowest = 1, highest = 0;
  for (uint64_t e = 0; e < 40; ++e)
    for (uint64_t t = 0; t < 50; ++t) {
      const double p = fading.p_at(1, e, t);
      sum += p;
      lowest = std::min(lowest, p);
      highest = std::max(highest, p);
      if (t) {
        EXPECT_LE(std::abs(p - fading.p_at(1, e, t - 1)), 0.1 * 2 * M_PI / 50 + 1e-12);  // slow
      }
    }
  EXPECT_NEAR(sum / 2000, 0.2, 0.005);
  EXPECT_NEAR(lowest, 0.1, 0.002);
  EXPECT_NEAR(highest, 0.3, 0.002);
  EXPECT_NE(fading.p_at(1, 0, 0), fading.p_at(1, 1, 0));  // each episode its own phase
}

// Near 0 and 0.5 the swing narrows: p stays the mean flip rate, and p = 0 is noise-free.
TEST(FadingChannel, PIsTheMeanFlipRateEvenNearTheEdges) {
  for (double p : {0.0, 0.01, 0.45, 0.5}) {
    const FadingChannel fading(p, 0.1, 10);
    EXPECT_DOUBLE_EQ(fading.swing(), std::min(0.1, std::min(p, 0.5 - p))) << p;
    double sum = 0, lowest = 1, highest = 0;
    for (uint64_t e = 0; e < 100; ++e)
      for (uint64_t t = 0; t < 10; ++t) {
        const double at = fading.p_at(1, e, t);
        sum += at;
        lowest = std::min(lowest, at);
        highest = std::max(highest, at);
      }
    EXPECT_NEAR(sum / 1000, p, 1e-9) << p;  // ten steps a period: the sine's samples sum to zero
    EXPECT_GE(lowest, 0.0);
    EXPECT_LE(highest, 0.5);
  }
  const FadingChannel silent(0.0, 0.3, 64);
  int flips = 0;
  for (uint32_t c = 0; c < 100; ++c) {
    BitFrame f;
    f.reset(960);
    flips += silent.apply({8, 3, c, 1, c}, f);
  }
  EXPECT_EQ(flips, 0);
}

TEST(FadingChannel, FlipsAtTheRateOfItsMoment) {
  const FadingChannel fading(0.2, 0.15, 64);
  for (uint64_t t : {0, 16, 32, 48}) {
    long flips = 0;
    for (uint32_t c = 0; c < 200; ++c) {
      BitFrame f = zeros(960);
      flips += fading.apply({8, 3, t, 1, c}, f);
    }
    EXPECT_NEAR(static_cast<double>(flips) / (200 * 960), fading.p_at(8, 3, t), 0.01) << t;
  }
}

TEST(MakeChannel, BuildsEachModelAndNamesWhatIsWrong) {
  ChannelSpec spec;
  spec.p = 0.1;
  for (const char* model : kChannelModelNames) {
    spec.model = model;
    EXPECT_EQ(make_channel(spec)->describe().rfind(model, 0), 0U) << model;
  }
  spec.model = "awgn";
  EXPECT_THROW(make_channel(spec), std::invalid_argument);
  spec.model = "fading";
  spec.period = 0;
  try {
    make_channel(spec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("period"), std::string::npos);
  }
}

TEST(BitErasureChannel, ErasesAtItsRateAndSaysWhich) {
  const BitErasureChannel bec(0.25);
  EXPECT_TRUE(bec.erases());
  long lost = 0;
  for (uint32_t c = 0; c < 400; ++c) {
    BitFrame f, mask;
    for (int i = 0; i < 96; ++i) f.append(1, 1);  // all ones: an erased bit shows as a 0
    const int n = bec.apply({2, 0, 0, 1, c}, f, &mask);
    ASSERT_EQ(mask.size(), 96);
    int marked = 0;
    for (int i = 0; i < 96; ++i) {
      marked += mask.bit(i) ? 1 : 0;
      EXPECT_EQ(f.bit(i), !mask.bit(i)) << i;  // every erased bit carries 0, every kept bit is intact
    }
    EXPECT_EQ(n, marked);
    lost += n;
  }
  EXPECT_NEAR(static_cast<double>(lost) / (400 * 96), 0.25, 0.01);
  // The flipping channels mark nothing.
  BitFrame f = zeros(96), mask;
  BinarySymmetricChannel(0.3).apply({2, 0, 0, 1, 0}, f, &mask);
  EXPECT_EQ(mask, zeros(96));
}

TEST(BitErasureChannel, WithoutAMaskALostBitIsACoin) {
  const BitErasureChannel bec(0.5);
  long ones = 0;
  for (uint32_t c = 0; c < 200; ++c) {
    BitFrame f = zeros(96);
    bec.apply({2, 0, 0, 1, c}, f);
    for (int i = 0; i < 96; ++i) ones += f.bit(i) ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(ones) / (200 * 96), 0.25, 0.02);  // half erased, half of those read 1
}

}  // namespace
}  // namespace gs
