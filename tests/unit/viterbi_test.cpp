// The decoder's every path against raw libfec (init, update_blk, chainback: no
// shortcut): the AVX-512 and AVX2 trellises (each where the CPU has it), the portable
// one, the certified shortcut and the whole decode() must give the very same message
// on every vector, ties included.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "gs/base/rng.h"
#include "gs/link/channel.h"
#include "gs/link/coded_link.h"
#include "gs/link/convolutional.h"

extern "C" {
#include <fec.h>
}

namespace gs {
namespace {

constexpr int kTail = ConvolutionalCode::kConstraint - 1;
const int kLengths[] = {1, 2, 13, 14, 15, 26, 41, 200, 528};

struct SimdTrellis {
  ViterbiTrellis trellis;
  const char* name;
};
const SimdTrellis kSimdTrellises[] = {{ViterbiTrellis::Avx2, "AVX2"}, {ViterbiTrellis::Avx512, "AVX-512"}};

BitFrame libfec_message(const std::vector<unsigned char>& symbols, int message_bits) {
  void* fec = create_viterbi615(message_bits);
  std::vector<unsigned char> readable = symbols, packed(static_cast<size_t>(message_bits / 8 + 1));
  init_viterbi615(fec, 0);
  update_viterbi615_blk(fec, readable.data(), message_bits + kTail);
  chainback_viterbi615(fec, packed.data(), static_cast<unsigned>(message_bits), 0);
  delete_viterbi615(fec);
  BitFrame message;
  for (int i = 0; i < message_bits; ++i) message.append((packed[static_cast<size_t>(i / 8)] >> (7 - i % 8)) & 1U, 1);
  return message;
}

// Checks every path on one vector of symbols; counts what it checked.
class Agreement {
 public:
  BitFrame symbols(ViterbiDecoder& decoder, const std::vector<unsigned char>& y, const std::string& what) {
    const BitFrame expected = libfec_message(y, decoder.message_bits());
    BitFrame got;
    decoder.decode_trellis(y.data(), ViterbiTrellis::Portable, got);
    EXPECT_EQ(got, expected) << "portable trellis, " << what;
    for (const auto& simd : kSimdTrellises)
      if (ViterbiDecoder::available(simd.trellis)) {
        decoder.decode_trellis(y.data(), simd.trellis, got);
        EXPECT_EQ(got, expected) << simd.name << " trellis, " << what;
        ++on_simd[static_cast<int>(simd.trellis)];
      }
    if (decoder.decode_certified(y.data(), got)) {
      EXPECT_EQ(got, expected) << "certified shortcut, " << what;
      ++certified;
    }
    ++vectors;
    return expected;
  }
  void soft(ViterbiDecoder& decoder, const std::vector<int>& votes, const std::string& what) {
    std::vector<unsigned char> y(votes.size());
    ViterbiDecoder::quantise(votes.data(), static_cast<int>(votes.size()), y.data());
    const BitFrame expected = symbols(decoder, y, what);
    BitFrame got;
    decoder.decode(votes.data(), got);
    EXPECT_EQ(got, expected) << "decode(), " << what;
  }
  int vectors = 0, certified = 0;
  int on_simd[3] = {0, 0, 0};  // vectors checked on each SIMD trellis, by ViterbiTrellis
};

BitFrame random_message(Rng& rng, int bits) {
  BitFrame m;
  for (int i = 0; i < bits; ++i) m.append(rng.next() >> 63, 1);
  return m;
}

BitFrame codeword(const BitFrame& message) {
  BitFrame coded;
  ConvolutionalCode::encode(message, coded);
  return coded;
}

bool flip(Rng& rng, double p) { return static_cast<double>(rng.next() >> 11) * 0x1.0p-53 < p; }

// `copies` receptions of each coded bit over BSC(p), each erased (no vote) with
// probability `erasure`, summed as a scout sums frames.
std::vector<int> noisy_votes(Rng& rng, const BitFrame& coded, double p, int copies, double erasure) {
  std::vector<int> soft(static_cast<size_t>(coded.size()), 0);
  for (int i = 0; i < coded.size(); ++i)
    for (int c = 0; c < copies; ++c)
      if (!flip(rng, erasure)) soft[static_cast<size_t>(i)] += (coded.bit(i) != flip(rng, p)) ? 1 : -1;
  return soft;
}


TEST(Viterbi, EveryPathIsLibfecOnNoisyVotesOfEveryLength) {
  Rng rng(101);
  Agreement agree;
  for (int bits : kLengths) {
    ViterbiDecoder decoder(bits);
    const int per_setting = bits <= 41 ? 4 : 1;  // long messages cost libfec tens of milliseconds
    for (double p : {0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5})
      for (int copies : {1, 2, 3, 6})
        for (double erasure : {0.0, 0.3})
          for (int n = 0; n < per_setting; ++n) {
            if (bits > 41 && copies == 2) continue;
            const BitFrame message = random_message(rng, bits);
            agree.soft(decoder, noisy_votes(rng, codeword(message), p, copies, erasure),
                       std::to_string(bits) + " bits, p " + std::to_string(p) + ", " + std::to_string(copies) +
                           " copies, erasure " + std::to_string(erasure));
          }
  }
  EXPECT_GT(agree.certified, 0);
  EXPECT_LT(agree.certified, agree.vectors);
  std::printf("noisy votes: %d vectors, %d certified, %d on AVX2, %d on AVX-512\n", agree.vectors, agree.certified,
              agree.on_simd[static_cast<int>(ViterbiTrellis::Avx2)], agree.on_simd[static_cast<int>(ViterbiTrellis::Avx512)]);
}

// FindingTreat's frames as the link carries them: 1 to 10 blocks (punctured to
// repeated), each channel model, erasures marked, up to 4 frames summed.
TEST(Viterbi, EveryPathIsLibfecOnTheLinksFrames) {
  const CompactLayout layout = CompactLayout::of(WorldSpec::finding_treat());
  CodedLink link(layout, 96, 10);
  ViterbiDecoder decoder(layout.frame_bits());
  Agreement agree;
  Rng rng(7);
  for (const char* model : {"bsc", "erasure", "gilbert_elliott"})
    for (double p : {0.1, 0.25, 0.4}) {
      const auto channel = make_channel(ChannelSpec{model, p});
      for (int copies = 1; copies <= 10; ++copies)
        for (int frames = 1; frames <= 4; frames += 3) {
          const Fields state{static_cast<uint8_t>(rng.uniform(5)), static_cast<uint8_t>(rng.uniform(5)), 1, 2, 3, 4, 2, 2, 4, 4};
          BitFrame coded;
          link.codeword(state, 2, coded);
          std::vector<BitFrame> blocks(static_cast<size_t>(copies)), erased(static_cast<size_t>(copies));
          std::vector<int> soft(static_cast<size_t>(link.coded_bits()), 0);
          for (int f = 0; f < frames; ++f) {
            link.spread(coded, copies, blocks.data());
            for (int c = 0; c < copies; ++c)
              channel->apply({1, rng.next(), 0, 1, static_cast<uint32_t>(c)}, blocks[static_cast<size_t>(c)],
                             &erased[static_cast<size_t>(c)]);
            link.gather(blocks.data(), channel->erases() ? erased.data() : nullptr, copies, soft.data());
          }
          agree.soft(decoder, soft,
                     std::string(model) + " p " + std::to_string(p) + ", " + std::to_string(copies) + " blocks, " +
                         std::to_string(frames) + " frames");
        }
    }
  std::printf("link frames: %d vectors, %d certified, %d on AVX2, %d on AVX-512\n", agree.vectors, agree.certified,
              agree.on_simd[static_cast<int>(ViterbiTrellis::Avx2)], agree.on_simd[static_cast<int>(ViterbiTrellis::Avx512)]);
}

// The existing tests' abstentions: zero votes on any bit but the first of each step.
TEST(Viterbi, EveryPathIsLibfecWithAbstentions) {
  Rng rng(21);
  Agreement agree;
  ViterbiDecoder decoder(41);
  for (int trial = 0; trial < 30; ++trial) {
    const BitFrame coded = codeword(random_message(rng, 41));
    std::vector<int> soft = noisy_votes(rng, coded, 0.0, 1, 0.0);
    for (size_t i = 0; i < soft.size(); ++i)
      if (i % 6 != 0 && rng.uniform(3) == 0) soft[i] = 0;
    agree.soft(decoder, soft, "abstentions, trial " + std::to_string(trial));
    soft[static_cast<size_t>(6 * rng.uniform(41))] *= -1;
    agree.soft(decoder, soft, "abstentions and one vote against, trial " + std::to_string(trial));
    for (size_t i = 0; i < soft.size(); ++i)
      if (rng.uniform(2) == 0) soft[i] = 0;  // and half of what is left, first bits too
    agree.soft(decoder, soft, "most votes abstaining, trial " + std::to_string(trial));
  }
}

TEST(Viterbi, EveryPathIsLibfecOnTies) {
  Rng rng(5);
  Agreement agree;
  for (int bits : kLengths) {
    ViterbiDecoder decoder(bits);
    const int coded = ConvolutionalCode::coded_bits(bits);
    agree.soft(decoder, std::vector<int>(static_cast<size_t>(coded), 0), "all votes zero, " + std::to_string(bits) + " bits");
    for (int n = 0; n < 3; ++n) {
      // Two codewords' votes summed: where they differ, exactly balanced.
      const std::vector<int> a = noisy_votes(rng, codeword(random_message(rng, bits)), 0.0, 1, 0.0);
      const std::vector<int> b = noisy_votes(rng, codeword(random_message(rng, bits)), 0.0, 1, 0.0);
      std::vector<int> sum(a.size());
      for (size_t i = 0; i < a.size(); ++i) sum[i] = a[i] + b[i];
      agree.soft(decoder, sum, "two codewords balanced, " + std::to_string(bits) + " bits");
      // Random votes in {-1, 0, 1}: every metric a small integer, ties everywhere.
      std::vector<int> coin(a.size());
      for (int& v : coin) v = static_cast<int>(rng.uniform(3)) - 1;
      agree.soft(decoder, coin, "votes of -1, 0, 1, " + std::to_string(bits) + " bits");
      // Symbols themselves near the middle: 127 and 128 only.
      std::vector<unsigned char> middle(a.size());
      for (auto& y : middle) y = static_cast<unsigned char>(127 + rng.uniform(2));
      agree.symbols(decoder, middle, "symbols 127 and 128, " + std::to_string(bits) + " bits");
    }
  }
}

// Two messages a few bits apart, received so that their codewords cost exactly the
// same: sure symbols where they agree, half of where they differ for each. Which
// one the trellis keeps is its tie rule, and it must be libfec's.
TEST(Viterbi, EveryPathIsLibfecOnExactTiesBetweenTwoCodewords) {
  Rng rng(19);
  Agreement agree;
  for (int bits : {2, 15, 41, 200}) {
    ViterbiDecoder decoder(bits);
    for (int trial = 0; trial < 24; ++trial) {
      const BitFrame a = random_message(rng, bits);
      BitFrame b = a;
      const int first = static_cast<int>(rng.uniform(static_cast<uint32_t>(bits)));
      for (int i = first; i < std::min(bits, first + 4); ++i)
        if (i == first || rng.uniform(2)) b.flip(i);
      const BitFrame ca = codeword(a), cb = codeword(b);
      std::vector<int> differ;
      for (int i = 0; i < ca.size(); ++i)
        if (ca.bit(i) != cb.bit(i)) differ.push_back(i);
      if (differ.size() % 2) differ.pop_back();  // that one position leans to a
      std::vector<unsigned char> y(static_cast<size_t>(ca.size()));
      for (int i = 0; i < ca.size(); ++i) y[static_cast<size_t>(i)] = ca.bit(i) ? 255 : 0;
      for (size_t k = differ.size() / 2; k < differ.size(); ++k)
        y[static_cast<size_t>(differ[k])] = cb.bit(differ[k]) ? 255 : 0;
      agree.symbols(decoder, y, "a tie, " + std::to_string(bits) + " bits, trial " + std::to_string(trial));
    }
  }
}

TEST(Viterbi, EveryPathIsLibfecOnSaturatingMagnitudes) {
  Rng rng(9);
  Agreement agree;
  for (int bits : {13, 41, 200}) {
    ViterbiDecoder decoder(bits);
    for (int n = 0; n < 4; ++n) {
      std::vector<int> soft = noisy_votes(rng, codeword(random_message(rng, bits)), 0.2, 3, 0.2);
      for (int& v : soft) v *= INT_MAX / 4;  // every vote at +-255 or 0 once scaled
      agree.soft(decoder, soft, "huge votes, " + std::to_string(bits) + " bits");
      for (int& v : soft) v = v / (INT_MAX / 4);
      soft[static_cast<size_t>(rng.uniform(static_cast<uint32_t>(soft.size())))] = INT_MAX;  // one vote dwarfs the rest:
      agree.soft(decoder, soft, "one vote dwarfing, " + std::to_string(bits) + " bits");  // they all become 128
      std::vector<unsigned char> extremes(soft.size());
      for (auto& y : extremes) y = rng.uniform(2) ? 255 : 0;
      agree.symbols(decoder, extremes, "symbols 0 and 255 at random, " + std::to_string(bits) + " bits");
    }
  }
}

TEST(Viterbi, EveryPathIsLibfecAtHalfTheFreeDistance) {
  // 27 hard errors are always corrected; 28 may tie with another codeword.
  Rng rng(11);
  Agreement agree;
  for (int bits : {15, 41, 200}) {
    ViterbiDecoder decoder(bits);
    for (int errors : {27, 28, 29})
      for (int trial = 0; trial < 8; ++trial) {
        std::vector<int> soft = noisy_votes(rng, codeword(random_message(rng, bits)), 0.0, 1, 0.0);
        // Clustered (where a lightest codeword could sit) or spread out.
        const int span = trial % 2 ? static_cast<int>(soft.size()) : std::min(static_cast<int>(soft.size()), 90);
        const int start = static_cast<int>(rng.uniform(static_cast<uint32_t>(soft.size() - span + 1)));
        std::vector<int> positions(static_cast<size_t>(span));
        for (int i = 0; i < span; ++i) positions[static_cast<size_t>(i)] = start + i;
        for (int e = 0; e < errors; ++e) {
          std::swap(positions[static_cast<size_t>(e)], positions[static_cast<size_t>(e + static_cast<int>(rng.uniform(static_cast<uint32_t>(span - e))))]);
          soft[static_cast<size_t>(positions[static_cast<size_t>(e)])] *= -1;
        }
        agree.soft(decoder, soft, std::to_string(errors) + " errors, " + std::to_string(bits) + " bits, trial " + std::to_string(trial));
      }
  }
}

// The encoder started in another state: libfec charges such a path only 1000, so
// a clear enough reception of it beats every path from state 0. Symbols at every
// confidence sweep the answer across that threshold.
TEST(Viterbi, EveryPathIsLibfecWhenAnotherStartStateWins) {
  Rng rng(13);
  Agreement agree;
  for (int bits : {14, 41, 200}) {
    ViterbiDecoder decoder(bits);
    for (int trial = 0; trial < 6; ++trial) {
      BitFrame primed;
      primed.append(rng.next() | 1U, kTail);  // the register before the message
      const BitFrame message = random_message(rng, bits);
      for (int i = 0; i < bits; ++i) primed.append(message.bit(i), 1);
      const BitFrame coded = codeword(primed);  // drop the priming steps' outputs:
      for (int confidence : {1, 2, 3, 5, 8, 13, 40, 127}) {
        std::vector<unsigned char> y(static_cast<size_t>(ConvolutionalCode::coded_bits(bits)));
        for (size_t i = 0; i < y.size(); ++i)
          y[i] = static_cast<unsigned char>(coded.bit(static_cast<int>(i) + kTail * ConvolutionalCode::kRate) ? 128 + confidence : 127 - confidence);
        agree.symbols(decoder, y, "primed start, confidence " + std::to_string(confidence) + ", " + std::to_string(bits) + " bits");
      }
    }
  }
}

TEST(Viterbi, TheCertificateHoldsOnCleanFramesAndTheWidestTrellisIsChosen) {
  Rng rng(17);
  for (int bits : kLengths) {
    ViterbiDecoder decoder(bits);
    const BitFrame message = random_message(rng, bits);
    const std::vector<int> soft = noisy_votes(rng, codeword(message), 0.0, 1, 0.0);
    std::vector<unsigned char> y(soft.size());
    ViterbiDecoder::quantise(soft.data(), static_cast<int>(soft.size()), y.data());
    BitFrame got;
    EXPECT_TRUE(decoder.decode_certified(y.data(), got)) << bits;
    EXPECT_EQ(got, message) << bits;
  }
  const ViterbiTrellis widest = ViterbiDecoder::available(ViterbiTrellis::Avx512) ? ViterbiTrellis::Avx512
                                : ViterbiDecoder::available(ViterbiTrellis::Avx2)   ? ViterbiTrellis::Avx2
                                                                                    : ViterbiTrellis::Portable;
  EXPECT_EQ(ViterbiDecoder(41).trellis(), widest);
}

// Every test above checks each vector on every SIMD trellis the CPU has; this says
// whether the AVX-512 one is among them here, and that it is counted.
TEST(Viterbi, EveryVectorIsCheckedOnTheAvx512TrellisWhereTheCpuHasIt) {
  if (!ViterbiDecoder::available(ViterbiTrellis::Avx512))
    GTEST_SKIP() << "this CPU lacks AVX-512F or AVX-512BW: the AVX-512 trellis is not run, the other paths are checked";
  Rng rng(23);
  Agreement agree;
  ViterbiDecoder decoder(41);
  for (int n = 0; n < 8; ++n)
    agree.soft(decoder, noisy_votes(rng, codeword(random_message(rng, 41)), 0.3, 2, 0.1), "trial " + std::to_string(n));
  EXPECT_EQ(agree.on_simd[static_cast<int>(ViterbiTrellis::Avx512)], agree.vectors);
  // A decoder made for the portable trellis has no SIMD memory yet: it makes it.
  setenv("GS_VITERBI", "portable", 1);
  ViterbiDecoder portable(41);
  unsetenv("GS_VITERBI");
  BitFrame expected, got;
  std::vector<unsigned char> y(static_cast<size_t>(ConvolutionalCode::coded_bits(41)), 127);
  portable.decode_trellis(y.data(), ViterbiTrellis::Portable, expected);
  portable.decode_trellis(y.data(), ViterbiTrellis::Avx512, got);
  EXPECT_EQ(got, expected);
}

TEST(Viterbi, GsViterbiForcesATrellis) {
  setenv("GS_VITERBI", "portable", 1);
  EXPECT_EQ(ViterbiDecoder(41).trellis(), ViterbiTrellis::Portable);
  setenv("GS_VITERBI", "fastest", 1);
  EXPECT_THROW(ViterbiDecoder(41), std::invalid_argument);
  for (const auto& [name, trellis] : {std::pair{"avx2", ViterbiTrellis::Avx2}, std::pair{"avx512", ViterbiTrellis::Avx512}}) {
    setenv("GS_VITERBI", name, 1);
    if (ViterbiDecoder::available(trellis))
      EXPECT_EQ(ViterbiDecoder(41).trellis(), trellis) << name;
    else
      EXPECT_THROW(ViterbiDecoder(41), std::runtime_error) << name << " on a CPU without it";
  }
  unsetenv("GS_VITERBI");
}

TEST(Viterbi, AnyLengthThatFitsIsAccepted) {
  EXPECT_THROW(ViterbiDecoder(0), std::invalid_argument);
  EXPECT_THROW(ViterbiDecoder(-3), std::invalid_argument);
  EXPECT_THROW(ViterbiDecoder(INT_MAX), std::invalid_argument);
  EXPECT_NO_THROW(ViterbiDecoder(528));
  EXPECT_NO_THROW(ViterbiDecoder(2000));
}

}  // namespace
}  // namespace gs
