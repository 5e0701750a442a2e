// The K = 15, rate-1/6 trellis on AVX2, 16 states per vector, giving exactly the
// path libfec's portable decoder gives: the same integer metrics (16-bit here,
// renormalised before they could overflow, so no sum ever saturates or wraps), the
// same tie rule, the same chainback from state 0.
#include "viterbi_avx2.h"

#include <immintrin.h>

extern "C" {
#include <fec.h>
}

namespace gs::viterbi615 {

namespace {

constexpr int kButterflies = kStates / 2;     // butterfly i joins states i, i + 8192 into 2i, 2i + 1
constexpr int kLanes = 16;
constexpr int kVectors = kButterflies / kLanes;  // 512 vector butterflies a full step
constexpr int kPatterns = 64;                    // the 6 outputs of a branch, as bits
constexpr int kBranchMax = 6 * 255;              // a branch's metric and its complement sum to this
constexpr int kMetricMax = 65535;
// Any state is reached from the best state of 14 steps back: after renormalising
// (subtracting the smallest metric) no metric exceeds 14 branch maxima.
constexpr int kSpreadMax = kTail * kBranchMax;
constexpr int kLibfecStartMetric = 1000;  // libfec's metric for every start state but 0
constexpr unsigned kPolynomials[6] = {V615POLYA, V615POLYB, V615POLYC, V615POLYD, V615POLYE, V615POLYF};

// Bit k: the output of polynomial k for this register (newest bit lowest). Outputs
// are linear, so registers with disjoint bits XOR their patterns.
unsigned output_pattern(unsigned reg) {
  unsigned pattern = 0;
  for (int k = 0; k < 6; ++k) pattern |= static_cast<unsigned>(__builtin_parity(reg & kPolynomials[k])) << k;
  return pattern;
}

short to_short(int value) { return static_cast<short>(value); }

// libfec's branch metric is sum_k (output_k ? 255 - y_k : y_k). For 16 butterflies
// whose registers are base ^ lane_register[l], table[p] holds their 16 metrics when
// base's outputs are the pattern p: 64 vectors a step instead of 512 computed ones.
void fill_branch_table(const uint8_t* y, const uint16_t* lane_patterns, __m256i* table) {
  const __m256i lanes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lane_patterns));
  __m256i toggle[6];
  __m256i metric = _mm256_setzero_si256();
  for (int k = 0; k < 6; ++k) {
    const __m256i bit = _mm256_set1_epi16(to_short(1 << k));
    const __m256i output_one = _mm256_cmpeq_epi16(_mm256_and_si256(lanes, bit), bit);
    const __m256i cost = _mm256_blendv_epi8(_mm256_set1_epi16(to_short(y[k])), _mm256_set1_epi16(to_short(255 - y[k])), output_one);
    metric = _mm256_add_epi16(metric, cost);
    toggle[k] = _mm256_sub_epi16(_mm256_set1_epi16(255), _mm256_add_epi16(cost, cost));  // the other cost minus this one
  }
  table[0] = metric;
  for (int p = 1; p < kPatterns; ++p) table[p] = _mm256_add_epi16(table[p & (p - 1)], toggle[__builtin_ctz(static_cast<unsigned>(p))]);
}

__m256i load(const uint16_t* at) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at)); }
void store(uint16_t* at, __m256i value) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(at), value); }

// One message bit: all 8,192 butterflies. Decisions (needed only from step 14 on,
// where chainback reads them) go one word per vector: bit (l & 7) + 8 * b + 16 * (l >> 3)
// for state 2i + b, i = 16v + l, as packs + movemask lay them out.
template <bool kDecide>
void full_step(const uint16_t* old, uint16_t* next, const __m256i* table, const uint8_t* vector_patterns,
               uint32_t* decisions) {
  const __m256i branch_max = _mm256_set1_epi16(to_short(kBranchMax));
  for (int v = 0; v < kVectors; ++v) {
    const __m256i metric = table[vector_patterns[v]];
    const __m256i complement = _mm256_sub_epi16(branch_max, metric);
    const __m256i low = load(old + kLanes * v), high = load(old + kButterflies + kLanes * v);
    const __m256i m0 = _mm256_add_epi16(low, metric), m1 = _mm256_add_epi16(high, complement);
    const __m256i m2 = _mm256_add_epi16(low, complement), m3 = _mm256_add_epi16(high, metric);
    const __m256i even = _mm256_min_epu16(m0, m1), odd = _mm256_min_epu16(m2, m3);
    if (kDecide) {  // libfec decides m0 >= m1: on a tie the path from the upper half wins
      const __m256i from_high = _mm256_packs_epi16(_mm256_cmpeq_epi16(even, m1), _mm256_cmpeq_epi16(odd, m3));
      decisions[v] = static_cast<uint32_t>(_mm256_movemask_epi8(from_high));
    }
    const __m256i first = _mm256_unpacklo_epi16(even, odd), second = _mm256_unpackhi_epi16(even, odd);
    store(next + 2 * kLanes * v, _mm256_permute2x128_si256(first, second, 0x20));
    store(next + 2 * kLanes * v + kLanes, _mm256_permute2x128_si256(first, second, 0x31));
  }
}

// The tail's inputs are zeros and chainback starts from state 0, so after j tail
// steps only states that are multiples of 2^j matter; kept compacted (entry r is
// state 2^j r), step j is ACS(M[r], M[r + outputs]) along the 0 branch, in place.
// Decisions: bit 2l of word v for entry 16v + l.
void tail_vector_step(uint16_t* metrics, int j, const uint8_t* y, const uint8_t* vector_patterns, uint32_t* decisions) {
  const int outputs = kButterflies >> j;
  uint16_t lane_patterns[kLanes];
  for (int l = 0; l < kLanes; ++l) lane_patterns[l] = static_cast<uint16_t>(output_pattern((2U << j) * static_cast<unsigned>(l)));
  __m256i table[kPatterns];
  fill_branch_table(y, lane_patterns, table);
  const __m256i branch_max = _mm256_set1_epi16(to_short(kBranchMax));
  for (int v = 0; v < outputs / kLanes; ++v) {
    const __m256i metric = table[vector_patterns[v << j]];  // register 2^(j+1) * 16v = 32 * (v << j)
    const __m256i m0 = _mm256_add_epi16(load(metrics + kLanes * v), metric);
    const __m256i m1 = _mm256_add_epi16(load(metrics + outputs + kLanes * v), _mm256_sub_epi16(branch_max, metric));
    const __m256i best = _mm256_min_epu16(m0, m1);
    store(metrics + kLanes * v, best);
    decisions[v] = static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi16(best, m1)));
  }
}

// The last tail steps, under 16 states: bit r of the word for entry r.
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

void renormalise(uint16_t* metrics, int count) {
  int smallest = kMetricMax;
  if (count >= kLanes) {
    __m256i low = load(metrics);
    for (int i = kLanes; i < count; i += kLanes) low = _mm256_min_epu16(low, load(metrics + i));
    const __m128i halves = _mm_min_epu16(_mm256_castsi256_si128(low), _mm256_extracti128_si256(low, 1));
    smallest = _mm_extract_epi16(_mm_minpos_epu16(halves), 0);
    const __m256i minimum = _mm256_set1_epi16(to_short(smallest));
    for (int i = 0; i < count; i += kLanes) store(metrics + i, _mm256_sub_epi16(load(metrics + i), minimum));
    return;
  }
  for (int i = 0; i < count; ++i) smallest = metrics[i] < smallest ? metrics[i] : smallest;
  for (int i = 0; i < count; ++i) metrics[i] = static_cast<uint16_t>(metrics[i] - smallest);
}

// Metrics grow by at most one branch maximum a step: renormalise only when the
// next step could pass 65535.
class MetricCeiling {
 public:
  void before_step(uint16_t* metrics, int count) {
    if (ceiling_ > kMetricMax - kBranchMax) {
      renormalise(metrics, count);
      ceiling_ = kSpreadMax;
    }
    ceiling_ += kBranchMax;
  }

 private:
  int ceiling_ = kLibfecStartMetric;
};

}  // namespace

void decode_avx2(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                 uint32_t* tail_decisions, uint8_t* bits) {
  uint8_t vector_patterns[kVectors];  // outputs of register 32v
  vector_patterns[0] = 0;
  for (int v = 1; v < kVectors; ++v)
    vector_patterns[v] = static_cast<uint8_t>(vector_patterns[v & (v - 1)] ^ output_pattern(32U << __builtin_ctz(static_cast<unsigned>(v))));
  uint16_t lane_patterns[kLanes];  // outputs of register 2l
  for (int l = 0; l < kLanes; ++l) lane_patterns[l] = static_cast<uint16_t>(output_pattern(2U * static_cast<unsigned>(l)));

  uint16_t* old = metrics;
  uint16_t* next = metrics + kStates;
  for (int s = 0; s < kStates; ++s) old[s] = kLibfecStartMetric;
  old[0] = 0;
  MetricCeiling ceiling;
  __m256i table[kPatterns];
  for (int t = 0; t < message_bits; ++t) {
    ceiling.before_step(old, kStates);
    fill_branch_table(symbols + static_cast<ptrdiff_t>(6) * t, lane_patterns, table);
    if (t >= kTail)
      full_step<true>(old, next, table, vector_patterns, decisions + static_cast<ptrdiff_t>(t - kTail) * kVectors);
    else
      full_step<false>(old, next, table, vector_patterns, nullptr);
    uint16_t* swap = old;
    old = next;
    next = swap;
  }

  int tail_offset[kTail];
  uint32_t* words = tail_decisions;
  for (int j = 0; j < kTail; ++j) {
    const int outputs = kButterflies >> j;
    ceiling.before_step(old, 2 * outputs);
    const uint8_t* y = symbols + static_cast<ptrdiff_t>(6) * (message_bits + j);
    tail_offset[j] = static_cast<int>(words - tail_decisions);
    if (outputs >= kLanes) {
      tail_vector_step(old, j, y, vector_patterns, words);
      words += outputs / kLanes;
    } else {
      *words++ = tail_scalar_step(old, j, y);
    }
  }

  // Chainback from state 0: through the tail to the state after the last message
  // bit, then through the message's decisions.
  unsigned entry = 0;
  for (int j = kTail - 1; j >= 0; --j) {
    const int outputs = kButterflies >> j;
    const bool vector = outputs >= kLanes;
    const uint32_t word = tail_decisions[tail_offset[j] + (vector ? static_cast<int>(entry) / kLanes : 0)];
    const unsigned bit = vector ? 2 * (entry % kLanes) : entry;
    if ((word >> bit) & 1U) entry += static_cast<unsigned>(outputs);
  }
  unsigned state = entry;
  for (int t = message_bits - 1; t >= kTail; --t) {
    bits[t] = static_cast<uint8_t>(state & 1U);
    const unsigned i = state >> 1, lane = i % kLanes;
    const unsigned bit = (lane & 7U) + 8 * (state & 1U) + 16 * (lane >> 3);
    const unsigned from_high = (decisions[static_cast<ptrdiff_t>(t - kTail) * kVectors + i / kLanes] >> bit) & 1U;
    state = (from_high << (kTail - 1)) | i;
  }
  // The state now holds the first min(message_bits, 14) bits, the newest lowest.
  const int first = message_bits < kTail ? message_bits : kTail;
  for (int u = 0; u < first; ++u) bits[u] = static_cast<uint8_t>((state >> (first - 1 - u)) & 1U);
}

}  // namespace gs::viterbi615
