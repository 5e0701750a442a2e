// The decoder's shortcut: a greedy codeword, and a proof, in libfec's own quantised
// metric, that the trellis would give exactly it.
//
// Costs: symbol y (0 a sure 0, 255 a sure 1) costs y for a 0 and 255 - y for a 1, as
// in libfec. The candidate c starts in state 0 and ends there (its tail is zeros). At
// each coded position i, delta_i = cost(other bit) - cost(c_i) = +-(255 - 2y), odd,
// never 0. The trellis returns the cheapest path into state 0 at the end, among:
//  - terminated codewords c' != c from state 0: c' - c is a nonzero terminated
//    codeword, so they differ in a set D of at least 56 positions (the free
//    distance) and cost(c') - cost(c) = sum over D of delta_i, which is at least the
//    sum of every negative delta plus the smallest positive ones that make up 56
//    positions;
//  - paths from any other start state: libfec starts those at metric 1000, and their
//    outputs differ from c's anywhere, so they cost at least 1000 + the sum of every
//    negative delta more than c.
// When both bounds are positive, c is strictly the cheapest: no tie, no other
// answer, whatever the trellis's tie rule.
#include <algorithm>
#include <array>
#include <cstddef>

#include "gs/link/convolutional.h"

extern "C" {
#include <fec.h>
}

namespace gs {

namespace {

constexpr int kPolynomials[ConvolutionalCode::kRate] = {V615POLYA, V615POLYB, V615POLYC,
                                                        V615POLYD, V615POLYE, V615POLYF};
constexpr int kLibfecStartMetric = 1000;
constexpr int kSymbolMax = 255;

// The lower bound on every other path's extra cost, from the candidate's deltas.
class DeltaBound {
 public:
  void add(int delta) {
    if (delta < 0) {
      negative_sum_ += delta;
      ++negatives_;
    } else {
      ++positives_by_size_[static_cast<size_t>(delta / 2)];
    }
  }
  // Negative deltas only accumulate: once they outweigh libfec's start metric, no
  // later position can save the proof.
  bool hopeless() const { return kLibfecStartMetric + negative_sum_ <= 0; }
  bool proves_unique() const { return !hopeless() && other_codewords_bound() > 0; }

 private:
  int other_codewords_bound() const {
    int bound = negative_sum_, needed = ConvolutionalCode::kFreeDistance - negatives_;
    for (size_t half = 0; half < positives_by_size_.size() && needed > 0; ++half) {
      const int taken = std::min(needed, positives_by_size_[half]);
      bound += taken * static_cast<int>(2 * half + 1);
      needed -= taken;
    }
    return bound;
  }

  int negative_sum_ = 0, negatives_ = 0;
  std::array<int, kSymbolMax / 2 + 1> positives_by_size_{};  // positive deltas are 1, 3, ..., 255
};

}  // namespace

bool ViterbiDecoder::decode_certified(const unsigned char* symbols, BitFrame& message) const {
  const unsigned state_mask = (1U << (ConvolutionalCode::kConstraint - 1)) - 1;
  const unsigned register_mask = (1U << ConvolutionalCode::kConstraint) - 1;
  DeltaBound bound;
  message.clear();
  unsigned state = 0;
  for (int t = 0; t < message_bits_ + ConvolutionalCode::kConstraint - 1; ++t) {
    const unsigned char* y = symbols + static_cast<ptrdiff_t>(t) * ConvolutionalCode::kRate;
    // Every polynomial taps the newest bit, so a 1 flips all six outputs of a 0.
    const unsigned reg = (state << 1) & register_mask;
    int zero_cost = 0;
    unsigned outputs = 0;
    for (int k = 0; k < ConvolutionalCode::kRate; ++k) {
      const unsigned out = static_cast<unsigned>(__builtin_parity(reg & static_cast<unsigned>(kPolynomials[k])));
      outputs |= out << k;
      zero_cost += out ? kSymbolMax - y[k] : y[k];
    }
    const unsigned bit = t < message_bits_ && ConvolutionalCode::kRate * kSymbolMax - zero_cost < zero_cost ? 1U : 0U;
    if (bit) outputs ^= (1U << ConvolutionalCode::kRate) - 1;
    for (int k = 0; k < ConvolutionalCode::kRate; ++k)
      bound.add((outputs >> k) & 1U ? 2 * y[k] - kSymbolMax : kSymbolMax - 2 * y[k]);
    if (bound.hopeless()) return false;
    state = ((state << 1) | bit) & state_mask;
    if (t < message_bits_) message.append(bit, 1);
  }
  return bound.proves_unique();
}

}  // namespace gs
