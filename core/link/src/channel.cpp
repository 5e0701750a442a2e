#include "gs/link/channel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gs/base/rng.h"

namespace gs {

uint64_t NoiseKey::receiver_hash() const {
  uint64_t h = hash_combine(0x6E6F697365ULL, seed);
  h = hash_combine(h, episode);
  h = hash_combine(h, step);
  return hash_combine(h, receiver);
}

uint64_t NoiseKey::hash() const { return hash_combine(receiver_stream ? receiver_stream : receiver_hash(), copy); }

namespace {

uint64_t fraction64(double p) { return p >= 1.0 ? ~0ULL : static_cast<uint64_t>(std::ldexp(p, 64)); }

uint64_t bsc_threshold(double p) { return p == 0.5 ? (1ULL << 63) : fraction64(p); }

// The mask of the bits of word w that a lane-parallel draw with probability
// threshold / 2^64 picks, drawing from `stream`.
uint64_t pick_bits(uint64_t stream, uint64_t threshold, int w) {
  // Each of the 64 lanes compares its own uniform U with p, one binary digit at
  // a time from the most significant; a lane is decided at its first digit that
  // differs from p's. Exact for p as a 64-bit fraction, and about 8 draws per
  // word for any p. Draw k of word w is always number w*64+k of this copy's
  // stream, so a bit's fate depends only on the key and its position.
  uint64_t picked = 0;
  uint64_t undecided = ~0ULL;
  for (int digit = 0; digit < 64 && undecided; ++digit) {
    const uint64_t u = draw(stream, static_cast<uint64_t>(w) * 64 + digit);
    if ((threshold >> (63 - digit)) & 1U) {
      picked |= undecided & ~u;  // U's digit 0 < p's digit 1: U < p
      undecided &= u;
    } else {
      undecided &= ~u;  // U's digit 1 > p's digit 0: U > p
    }
  }
  return picked;
}

// Flips each bit of `frame` with probability threshold / 2^64, drawing from `stream`.
int flip_bits(uint64_t stream, uint64_t threshold, BitFrame& frame) {
  if (threshold == 0) return 0;
  int flipped = 0;
  for (int w = 0; w < frame.word_count(); ++w) {
    uint64_t flips = pick_bits(stream, threshold, w);
    flips &= frame.word_mask(w);
    frame.set_word(w, frame.word(w) ^ flips);
    flipped += __builtin_popcountll(flips);
  }
  return flipped;
}

void check_p(const char* model, double p) {
  if (!(p >= 0.0 && p <= 0.5))
    throw std::invalid_argument("p: must be in [0, 0.5] for " + std::string(model) + ", got " + std::to_string(p));
}

}  // namespace

const char* const kChannelModelNames[4] = {"bsc", "gilbert_elliott", "fading", "erasure"};

std::unique_ptr<ChannelModel> make_channel(const ChannelSpec& spec) {
  if (spec.model == "bsc") return std::make_unique<BinarySymmetricChannel>(spec.p);
  if (spec.model == "gilbert_elliott") return std::make_unique<GilbertElliottChannel>(spec.p, spec.burst);
  if (spec.model == "fading") return std::make_unique<FadingChannel>(spec.p, spec.depth, spec.period);
  if (spec.model == "erasure") return std::make_unique<BitErasureChannel>(spec.p);
  throw std::invalid_argument("model: unknown channel model '" + spec.model +
                              "' (expected bsc, gilbert_elliott, fading or erasure)");
}

BinarySymmetricChannel::BinarySymmetricChannel(double p) : p_(p) {
  check_p("bsc", p);
  threshold_ = bsc_threshold(p);
}

int BinarySymmetricChannel::corrupt(const NoiseKey& key, BitFrame& frame, BitFrame*) const {
  return flip_bits(key.hash(), threshold_, frame);
}

GilbertElliottChannel::GilbertElliottChannel(double p, double burst) : p_(p), burst_(burst) {
  check_p("gilbert_elliott", p);
  if (!(burst >= 1.0)) throw std::invalid_argument("burst: must be at least 1 bit, got " + std::to_string(burst));
  const double bad = 2 * p;  // share of time in the bad state
  const double to_good = 1.0 / burst;
  const double to_bad = bad >= 1.0 ? 1.0 : to_good * bad / (1.0 - bad);
  if (to_bad > 1.0 + 1e-12)
    throw std::invalid_argument("burst: " + std::to_string(burst) + " bits is too short for a mean flip rate of " +
                                std::to_string(p) + " (need burst >= " + std::to_string(bad / (1 - bad)) + ")");
  bad_share_ = fraction64(bad);
  to_good_ = bad >= 1.0 ? 0 : fraction64(to_good);
  to_bad_ = fraction64(std::min(to_bad, 1.0));
}

int GilbertElliottChannel::corrupt(const NoiseKey& key, BitFrame& frame, BitFrame*) const {
  if (bad_share_ == 0) return 0;
  const uint64_t stream = key.hash();
  bool bad = draw(stream, 0) < bad_share_;
  int flipped = 0;
  for (int i = 0; i < frame.size(); ++i) {
    const uint64_t u = draw(stream, static_cast<uint64_t>(i) + 1);
    if (bad && (u & 1U)) {  // the low bit: noise; the rest: the chain's next move
      frame.flip(i);
      ++flipped;
    }
    const uint64_t move = u | 1U;
    bad = bad ? !(move < to_good_) : move < to_bad_;
  }
  return flipped;
}

std::string GilbertElliottChannel::describe() const {
  std::ostringstream s;
  s << "gilbert_elliott(p=" << p_ << ",burst=" << burst_ << ")";
  return s.str();
}

FadingChannel::FadingChannel(double p, double depth, int period)
    : p_(p), depth_(depth), swing_(std::min({depth, p, 0.5 - p})), period_(period) {
  check_p("fading", p);
  if (!(depth >= 0.0 && depth <= 0.5)) throw std::invalid_argument("depth: must be in [0, 0.5], got " + std::to_string(depth));
  if (period < 1) throw std::invalid_argument("period: must be at least 1 step, got " + std::to_string(period));
}

double FadingChannel::p_at(uint64_t seed, uint64_t episode, uint64_t step) const {
  const double phase = static_cast<double>(draw(hash_combine(hash_combine(0x66616465ULL, seed), episode), 0) >> 11) * 0x1.0p-53;
  const double t = static_cast<double>(step) / period_ + phase;
  // Within [0, 0.5] by the swing's choice; the clamp only absorbs rounding.
  return std::clamp(p_ + swing_ * std::sin(2 * M_PI * t), 0.0, 0.5);
}

int FadingChannel::corrupt(const NoiseKey& key, BitFrame& frame, BitFrame*) const {
  return flip_bits(key.hash(), bsc_threshold(p_at(key.seed, key.episode, key.step)), frame);
}

std::string FadingChannel::describe() const {
  std::ostringstream s;
  s << "fading(p=" << p_ << ",depth=" << depth_ << ",period=" << period_ << ")";
  return s.str();
}

std::string BinarySymmetricChannel::describe() const {
  std::ostringstream s;
  s << "bsc(p=" << p_ << ")";
  return s.str();
}

BitErasureChannel::BitErasureChannel(double p) : p_(p) {
  check_p("erasure", p);
  threshold_ = bsc_threshold(p);
}

int BitErasureChannel::corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const {
  if (threshold_ == 0) return 0;
  const uint64_t stream = key.hash();
  int lost = 0;
  for (int w = 0; w < frame.word_count(); ++w) {
    const uint64_t gone = pick_bits(stream, threshold_, w) & frame.word_mask(w);
    // The value a lost bit carries: 0 when the receiver is told, a coin otherwise.
    const uint64_t value = erased ? 0 : draw(hash_combine(stream, 0x636F696EULL), static_cast<uint64_t>(w));
    frame.set_word(w, (frame.word(w) & ~gone) | (value & gone));
    if (erased) erased->set_word(w, gone);
    lost += __builtin_popcountll(gone);
  }
  return lost;
}

std::string BitErasureChannel::describe() const {
  std::ostringstream s;
  s << "erasure(p=" << p_ << ")";
  return s.str();
}

}  // namespace gs
