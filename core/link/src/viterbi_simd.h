#pragma once
// The AVX2 trellis of the K = 15, rate-1/6 code (viterbi_avx2.cpp, the only file
// built with -mavx2; call it only where the CPU has AVX2). Plain declarations and
// pointers only: no inline code is shared with the rest of the library, so nothing
// compiled for AVX2 can be the copy the linker keeps for a CPU without it.
#include <cstddef>
#include <cstdint>

namespace gs::viterbi615 {

constexpr int kStates = 1 << 14;  // 2^(K - 1)
constexpr int kTail = 14;         // K - 1 zeros end every message
// Decision words for the pruned tail: 512 + 256 + ... + 1 vector steps, then one
// word for each of the four steps with fewer than 16 states left.
constexpr int kTailDecisionWords = 1023 + 4;
constexpr size_t decision_words(int message_bits) {
  return message_bits > kTail ? static_cast<size_t>(message_bits - kTail) * (kStates / 32) : 0;
}

// Exactly libfec's portable decoder (start metrics 0 for state 0 and 1000 for the
// others, the same branch metrics and tie rule, chainback from state 0), on 16-bit
// metrics renormalised before they could overflow. `symbols`: (message_bits + 14) * 6
// bytes, 0 a sure 0 and 255 a sure 1. Memory, 32-byte aligned: `metrics` 2 * kStates,
// `decisions` decision_words(message_bits), `tail_decisions` kTailDecisionWords.
// Writes message_bits bytes, each 0 or 1, to `bits`.
void decode_avx2(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                 uint32_t* tail_decisions, uint8_t* bits);

}  // namespace gs::viterbi615
