#include "gs/link/channel.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gs/base/rng.h"

namespace gs {

uint64_t NoiseKey::hash() const {
  uint64_t h = hash_combine(0x6E6F697365ULL, seed);
  h = hash_combine(h, episode);
  h = hash_combine(h, step);
  h = hash_combine(h, receiver);
  return hash_combine(h, copy);
}

BinarySymmetricChannel::BinarySymmetricChannel(double p) : p_(p) {
  if (!(p >= 0.0 && p <= 0.5))
    throw std::invalid_argument("bsc: p must be in [0, 0.5], got " + std::to_string(p));
  threshold_ = p == 0.5 ? (1ULL << 63) : static_cast<uint64_t>(std::ldexp(p, 64));
}

int BinarySymmetricChannel::apply(const NoiseKey& key, BitFrame& frame) const {
  if (threshold_ == 0) return 0;
  const uint64_t stream = key.hash();
  int flipped = 0;
  for (int w = 0; w < frame.word_count(); ++w) {
    // Each of the 64 lanes compares its own uniform U with p, one binary digit at
    // a time from the most significant; a lane is decided at its first digit that
    // differs from p's. Exact for p as a 64-bit fraction, and about 8 draws per
    // word for any p. Draw k of word w is always number w*64+k of this copy's
    // stream, so a bit's fate depends only on the key and its position.
    uint64_t flips = 0;
    uint64_t undecided = ~0ULL;
    for (int digit = 0; digit < 64 && undecided; ++digit) {
      const uint64_t u = draw(stream, static_cast<uint64_t>(w) * 64 + digit);
      if ((threshold_ >> (63 - digit)) & 1U) {
        flips |= undecided & ~u;  // U's digit 0 < p's digit 1: U < p
        undecided &= u;
      } else {
        undecided &= ~u;  // U's digit 1 > p's digit 0: U > p
      }
    }
    flips &= frame.word_mask(w);
    frame.set_word(w, frame.word(w) ^ flips);
    flipped += __builtin_popcountll(flips);
  }
  return flipped;
}

std::string BinarySymmetricChannel::describe() const {
  std::ostringstream s;
  s << "bsc(p=" << p_ << ")";
  return s.str();
}

}  // namespace gs
