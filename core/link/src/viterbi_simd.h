#pragma once
// The SIMD trellises of the K = 15, rate-1/6 code: AVX2 (viterbi_avx2.cpp, the only
// file built with -mavx2) and AVX-512BW (viterbi_avx512.cpp, the only file built with
// -mavx512f -mavx512bw); call each only where the CPU has its instructions. Plain
// declarations only: no inline code is shared with the rest of the library, so
// nothing compiled for AVX2 or AVX-512 can be the copy the linker keeps for a CPU
// without it (the one constexpr helper has internal linkage). What the two widths
// share is viterbi_trellis.h (templates instantiated per file on file-local types)
// and viterbi_simd.cpp (plain code, built without either flag).
#include <cstddef>
#include <cstdint>

namespace gs::viterbi615 {

constexpr int kStates = 1 << 14;  // 2^(K - 1)
constexpr int kTail = 14;         // K - 1 zeros end every message
// Decision words (32 bits) for the pruned tail, enough for either width: AVX2 needs
// 512 + 256 + ... + 1 vector steps, then one word for each of the four steps with
// fewer than 16 states left; AVX-512 needs 256 + ... + 1, then five.
constexpr int kTailDecisionWords = 1023 + 4;
// Two decision bits per butterfly from step 14 on, for either width.
static constexpr size_t decision_words(int message_bits) {
  return message_bits > kTail ? static_cast<size_t>(message_bits - kTail) * (kStates / 32) : 0;
}
// Both trellises load and store whole vectors of metrics: aligned to a cache line,
// no 64-byte vector straddles two.
constexpr size_t kMetricAlignment = 64;

// Exactly libfec's portable decoder (start metrics 0 for state 0 and 1000 for the
// others, the same branch metrics and tie rule, chainback from state 0), on 16-bit
// metrics renormalised before they could overflow. `symbols`: (message_bits + 14) * 6
// bytes, 0 a sure 0 and 255 a sure 1. Memory: `metrics` 2 * kStates, aligned to
// kMetricAlignment, `decisions` decision_words(message_bits), `tail_decisions`
// kTailDecisionWords. Writes message_bits bytes, each 0 or 1, to `bits`.
void decode_avx2(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                 uint32_t* tail_decisions, uint8_t* bits);
void decode_avx512(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                   uint32_t* tail_decisions, uint8_t* bits);

// The plain pieces both widths share (viterbi_simd.cpp).
// Bit k: the output of polynomial k for this register (newest bit lowest).
unsigned output_pattern(unsigned reg);
// patterns[n] = output_pattern(stride * n) for n < count,
// stride a power of two. Outputs are linear and the registers stride * n split into
// disjoint powers of two, so this is a XOR recurrence.
void fill_patterns(unsigned stride, int count, uint16_t* patterns);
// A tail step with fewer states left than a vector holds: entry r is state 2^j r,
// ACS(M[r], M[r + outputs]) along the 0 branch in place; bit r of the result is
// entry r's decision (1: from the upper half, libfec's choice on a tie).
uint32_t tail_scalar_step(uint16_t* metrics, int j, const uint8_t* y);
// Writes the first min(message_bits, 14) bits from the state the chainback reached.
void write_first_bits(unsigned state, int message_bits, uint8_t* bits);

}  // namespace gs::viterbi615
