// The K = 15, rate-1/6 trellis on AVX2, 16 states per vector, giving exactly the
// path libfec's portable decoder gives: the same integer metrics (16-bit here,
// renormalised before they could overflow, so no sum ever saturates or wraps), the
// same tie rule, the same chainback from state 0. The trellis is viterbi_trellis.h;
// this file holds only what is particular to AVX2's instructions.
#include <immintrin.h>

#include "viterbi_simd.h"
#include "viterbi_trellis.h"

namespace gs::viterbi615 {

namespace {

struct Avx2 {
  using Vec = __m256i;
  static constexpr int kLanes = 16;

  static Vec set1(int value) { return _mm256_set1_epi16(static_cast<short>(value)); }
  static Vec load(const uint16_t* at) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at)); }
  static void store(uint16_t* at, Vec value) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(at), value); }
  static Vec add(Vec a, Vec b) { return _mm256_add_epi16(a, b); }
  static Vec sub(Vec a, Vec b) { return _mm256_sub_epi16(a, b); }
  static Vec min(Vec a, Vec b) { return _mm256_min_epu16(a, b); }
  static Vec select(Vec lanes, int bit, Vec if_clear, Vec if_set) {
    const Vec mask = set1(bit);
    return _mm256_blendv_epi8(if_clear, if_set, _mm256_cmpeq_epi16(_mm256_and_si256(lanes, mask), mask));
  }
  // packs + movemask: bit (l & 7) + 8 * odd + 16 * (l >> 3), one word a vector.
  static void decide(Vec even, Vec m1, Vec odd, Vec m3, uint32_t* words) {
    const Vec from_high = _mm256_packs_epi16(_mm256_cmpeq_epi16(even, m1), _mm256_cmpeq_epi16(odd, m3));
    words[0] = static_cast<uint32_t>(_mm256_movemask_epi8(from_high));
  }
  static unsigned decision_bit(unsigned lane, unsigned odd) { return (lane & 7U) + 8 * odd + 16 * (lane >> 3); }
  // unpack interleaves within 128-bit halves; permute2x128 puts the halves in order.
  static void store_interleaved(uint16_t* at, Vec even, Vec odd) {
    const Vec first = _mm256_unpacklo_epi16(even, odd), second = _mm256_unpackhi_epi16(even, odd);
    store(at, _mm256_permute2x128_si256(first, second, 0x20));
    store(at + kLanes, _mm256_permute2x128_si256(first, second, 0x31));
  }
  // movemask of 16-bit lanes: two bits a lane, read the lower.
  static uint32_t tail_decide(Vec best, Vec m1) { return static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi16(best, m1))); }
  static unsigned tail_bit(unsigned lane) { return 2 * lane; }
  static int smallest(Vec value) {
    const __m128i halves = _mm_min_epu16(_mm256_castsi256_si128(value), _mm256_extracti128_si256(value, 1));
    return _mm_extract_epi16(_mm_minpos_epu16(halves), 0);
  }
};

}  // namespace

void decode_avx2(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                 uint32_t* tail_decisions, uint8_t* bits) {
  trellis::decode<Avx2>(symbols, message_bits, metrics, decisions, tail_decisions, bits);
}

}  // namespace gs::viterbi615
