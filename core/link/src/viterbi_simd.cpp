// The scalar pieces of the SIMD trellises, built without -mavx2 or -mavx512*: both
// widths call the same copy, and none of it needs vectors (once a decode, or a few
// states at a time).
#include "viterbi_simd.h"

extern "C" {
#include <fec.h>
}

namespace gs::viterbi615 {

namespace {
constexpr int kButterflies = kStates / 2;
constexpr int kBranchMax = 6 * 255;
constexpr unsigned kPolynomials[6] = {V615POLYA, V615POLYB, V615POLYC, V615POLYD, V615POLYE, V615POLYF};
}  // namespace

unsigned output_pattern(unsigned reg) {
  unsigned pattern = 0;
  for (int k = 0; k < 6; ++k) pattern |= static_cast<unsigned>(__builtin_parity(reg & kPolynomials[k])) << k;
  return pattern;
}

void fill_patterns(unsigned stride, int count, uint16_t* patterns) {
  patterns[0] = 0;
  for (int n = 1; n < count; ++n) {
    const unsigned lowest = static_cast<unsigned>(__builtin_ctz(static_cast<unsigned>(n)));
    patterns[n] = static_cast<uint16_t>(patterns[n & (n - 1)] ^ output_pattern(stride << lowest));
  }
}

uint32_t tail_scalar_step(uint16_t* metrics, int j, const uint8_t* y) {
  const int outputs = kButterflies >> j;
  uint32_t decisions = 0;
  for (int r = 0; r < outputs; ++r) {
    const unsigned pattern = output_pattern((2U << j) * static_cast<unsigned>(r));
    int metric = 0;
    for (int k = 0; k < 6; ++k) metric += (pattern >> k) & 1 ? 255 - y[k] : y[k];
    const int m0 = metrics[r] + metric, m1 = metrics[r + outputs] + kBranchMax - metric;
    const bool from_high = m0 >= m1;
    metrics[r] = static_cast<uint16_t>(from_high ? m1 : m0);
    decisions |= static_cast<uint32_t>(from_high) << r;
  }
  return decisions;
}

void write_first_bits(unsigned state, int message_bits, uint8_t* bits) {
  // The state holds the first min(message_bits, 14) bits, the newest lowest.
  const int first = message_bits < kTail ? message_bits : kTail;
  for (int u = 0; u < first; ++u) bits[u] = static_cast<uint8_t>((state >> (first - 1 - u)) & 1U);
}

}  // namespace gs::viterbi615
