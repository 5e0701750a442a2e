#pragma once
// The trellis both SIMD widths run (viterbi_avx2.cpp, viterbi_avx512.cpp), written
// once over a width W: W is a struct local to the file that includes this (an
// anonymous namespace), so every instantiation here has internal linkage and the
// linker can never take one file's copy, built for its instructions, for another's.
// Nothing here but templates and constants for the same reason.
//
// W provides, on vectors W::Vec of W::kLanes 16-bit lanes:
//   set1(int), load(const uint16_t*), store(uint16_t*, Vec), add, sub, min (unsigned);
//   select(lanes, bit, if_clear, if_set): per lane, lanes & bit ? if_set : if_clear;
//   decide(even, m1, odd, m3, words): the 2 * kLanes decisions of a vector of
//     butterflies (even == m1, odd == m3: from the upper half) into kLanes / 16 words,
//     and decision_bit(lane, odd): where state 2i + odd (i = kLanes v + lane) is in them;
//   store_interleaved(at, even, odd): at[2l] = even[l], at[2l + 1] = odd[l];
//   tail_decide(best, m1): a word of best == m1, and tail_bit(lane): where lane is in it;
//   smallest(Vec): the least lane.
#include <cstddef>
#include <cstdint>

#include "viterbi_simd.h"

namespace gs::viterbi615::trellis {

constexpr int kButterflies = kStates / 2;  // butterfly i joins states i, i + 8192 into 2i, 2i + 1
constexpr int kPatterns = 64;              // the 6 outputs of a branch, as bits
constexpr int kBranchMax = 6 * 255;        // a branch's metric and its complement sum to this
constexpr int kMetricMax = 65535;
// Any state is reached from the best state of 14 steps back: after renormalising
// (subtracting the smallest metric) no metric exceeds 14 branch maxima.
constexpr int kSpreadMax = kTail * kBranchMax;
constexpr int kLibfecStartMetric = 1000;  // libfec's metric for every start state but 0

// libfec's branch metric is sum_k (output_k ? 255 - y_k : y_k). For kLanes butterflies
// whose registers are base ^ lane_register[l], table[p] holds their metrics when
// base's outputs are the pattern p: 64 vectors a step instead of one per vector step.
template <class W>
void fill_branch_table(const uint8_t* y, typename W::Vec lane_patterns, typename W::Vec* table) {
  typename W::Vec toggle[6];
  typename W::Vec metric = W::set1(0);
  for (int k = 0; k < 6; ++k) {
    const auto cost = W::select(lane_patterns, 1 << k, W::set1(y[k]), W::set1(255 - y[k]));
    metric = W::add(metric, cost);
    toggle[k] = W::sub(W::set1(255), W::add(cost, cost));  // the other cost minus this one
  }
  table[0] = metric;
  for (int p = 1; p < kPatterns; ++p) table[p] = W::add(table[p & (p - 1)], toggle[__builtin_ctz(static_cast<unsigned>(p))]);
}

// One message bit: all 8,192 butterflies. Decisions (needed only from step 14 on,
// where chainback reads them) go kLanes / 16 words a vector, as W lays them out.
template <class W, bool kDecide>
void full_step(const uint16_t* old, uint16_t* next, const typename W::Vec* table, const uint16_t* vector_patterns,
               uint32_t* decisions) {
  constexpr int kVectors = kButterflies / W::kLanes, kWords = W::kLanes / 16;
  const auto branch_max = W::set1(kBranchMax);
  for (int v = 0; v < kVectors; ++v) {
    const auto metric = table[vector_patterns[v]];
    const auto complement = W::sub(branch_max, metric);
    const auto low = W::load(old + W::kLanes * v), high = W::load(old + kButterflies + W::kLanes * v);
    const auto m0 = W::add(low, metric), m1 = W::add(high, complement);
    const auto m2 = W::add(low, complement), m3 = W::add(high, metric);
    const auto even = W::min(m0, m1), odd = W::min(m2, m3);
    // libfec decides m0 >= m1: on a tie the path from the upper half wins.
    if (kDecide) W::decide(even, m1, odd, m3, decisions + kWords * v);
    W::store_interleaved(next + 2 * W::kLanes * v, even, odd);
  }
}

// The tail's inputs are zeros and chainback starts from state 0, so after j tail
// steps only states that are multiples of 2^j matter; kept compacted (entry r is
// state 2^j r), step j is ACS(M[r], M[r + outputs]) along the 0 branch, in place.
// One word of decisions a vector.
template <class W>
void tail_vector_step(uint16_t* metrics, int j, const uint8_t* y, const uint16_t* vector_patterns, uint32_t* decisions) {
  const int outputs = kButterflies >> j;
  uint16_t lane_patterns[W::kLanes];
  fill_patterns(2U << j, W::kLanes, lane_patterns);
  typename W::Vec table[kPatterns];
  fill_branch_table<W>(y, W::load(lane_patterns), table);
  const auto branch_max = W::set1(kBranchMax);
  for (int v = 0; v < outputs / W::kLanes; ++v) {
    // The register of entry kLanes v is 2^(j+1) kLanes v, that of vector v << j.
    const auto metric = table[vector_patterns[v << j]];
    const auto m0 = W::add(W::load(metrics + W::kLanes * v), metric);
    const auto m1 = W::add(W::load(metrics + outputs + W::kLanes * v), W::sub(branch_max, metric));
    const auto best = W::min(m0, m1);
    W::store(metrics + W::kLanes * v, best);
    decisions[v] = W::tail_decide(best, m1);
  }
}

template <class W>
void renormalise(uint16_t* metrics, int count) {
  int smallest = kMetricMax;
  if (count >= W::kLanes) {
    auto low = W::load(metrics);
    for (int i = W::kLanes; i < count; i += W::kLanes) low = W::min(low, W::load(metrics + i));
    const auto minimum = W::set1(W::smallest(low));
    for (int i = 0; i < count; i += W::kLanes) W::store(metrics + i, W::sub(W::load(metrics + i), minimum));
    return;
  }
  for (int i = 0; i < count; ++i) smallest = metrics[i] < smallest ? metrics[i] : smallest;
  for (int i = 0; i < count; ++i) metrics[i] = static_cast<uint16_t>(metrics[i] - smallest);
}

// Metrics grow by at most one branch maximum a step: renormalise only when the
// next step could pass 65535. (Subtracting one constant from every metric changes
// no comparison, so when it happens does not change the path.)
template <class W>
class MetricCeiling {
 public:
  void before_step(uint16_t* metrics, int count) {
    if (ceiling_ > kMetricMax - kBranchMax) {
      renormalise<W>(metrics, count);
      ceiling_ = kSpreadMax;
    }
    ceiling_ += kBranchMax;
  }

 private:
  int ceiling_ = kLibfecStartMetric;
};

// The whole decode, as viterbi_simd.h's decode_avx2 / decode_avx512 describe it.
template <class W>
void decode(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions, uint32_t* tail_decisions,
            uint8_t* bits) {
  constexpr int kLanes = W::kLanes, kVectors = kButterflies / kLanes, kWords = kLanes / 16;
  constexpr ptrdiff_t kStepWords = static_cast<ptrdiff_t>(kVectors) * kWords;  // kStates / 32 for either width
  uint16_t vector_patterns[kVectors];  // outputs of register 2 kLanes v
  fill_patterns(2U * kLanes, kVectors, vector_patterns);
  uint16_t lane_patterns[kLanes];  // outputs of register 2l
  fill_patterns(2U, kLanes, lane_patterns);
  const auto lanes = W::load(lane_patterns);

  uint16_t* old = metrics;
  uint16_t* next = metrics + kStates;
  for (int s = 0; s < kStates; ++s) old[s] = kLibfecStartMetric;
  old[0] = 0;
  MetricCeiling<W> ceiling;
  typename W::Vec table[kPatterns];
  for (int t = 0; t < message_bits; ++t) {
    ceiling.before_step(old, kStates);
    fill_branch_table<W>(symbols + static_cast<ptrdiff_t>(6) * t, lanes, table);
    if (t >= kTail)
      full_step<W, true>(old, next, table, vector_patterns, decisions + (t - kTail) * kStepWords);
    else
      full_step<W, false>(old, next, table, vector_patterns, nullptr);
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
      tail_vector_step<W>(old, j, y, vector_patterns, words);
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
    const unsigned bit = vector ? W::tail_bit(entry % kLanes) : entry;
    if ((word >> bit) & 1U) entry += static_cast<unsigned>(outputs);
  }
  unsigned state = entry;
  for (int t = message_bits - 1; t >= kTail; --t) {
    bits[t] = static_cast<uint8_t>(state & 1U);
    const unsigned i = state >> 1;
    const unsigned at = W::decision_bit(i % kLanes, state & 1U);
    const uint32_t word = decisions[(t - kTail) * kStepWords + kWords * static_cast<ptrdiff_t>(i / kLanes) + at / 32];
    const unsigned from_high = (word >> (at % 32)) & 1U;
    state = (from_high << (kTail - 1)) | i;
  }
  write_first_bits(state, message_bits, bits);
}

}  // namespace gs::viterbi615::trellis
