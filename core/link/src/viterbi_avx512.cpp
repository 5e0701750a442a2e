// The K = 15, rate-1/6 trellis on AVX-512BW, 32 states per vector: the same trellis
// as the AVX2 one (viterbi_trellis.h), so the same metrics, tie rule and chainback
// as libfec's portable decoder. This file holds only what is particular to
// AVX-512's instructions; its comparisons give bit masks directly, one bit a lane.
#include <immintrin.h>

#include "viterbi_simd.h"
#include "viterbi_trellis.h"

namespace gs::viterbi615 {

namespace {

// permutex2var indices interleaving a (0..31) and b (32..63): the first and the
// second half of a0 b0 a1 b1 ...
alignas(64) constexpr uint16_t kInterleaveFirst[32] = {0,  32, 1,  33, 2,  34, 3,  35, 4,  36, 5,  37, 6,  38, 7,  39,
                                                       8,  40, 9,  41, 10, 42, 11, 43, 12, 44, 13, 45, 14, 46, 15, 47};
alignas(64) constexpr uint16_t kInterleaveSecond[32] = {16, 48, 17, 49, 18, 50, 19, 51, 20, 52, 21, 53, 22, 54, 23, 55,
                                                        24, 56, 25, 57, 26, 58, 27, 59, 28, 60, 29, 61, 30, 62, 31, 63};

struct Avx512 {
  using Vec = __m512i;
  static constexpr int kLanes = 32;

  static Vec set1(int value) { return _mm512_set1_epi16(static_cast<short>(value)); }
  static Vec load(const uint16_t* at) { return _mm512_loadu_si512(at); }
  static void store(uint16_t* at, Vec value) { _mm512_storeu_si512(at, value); }
  static Vec add(Vec a, Vec b) { return _mm512_add_epi16(a, b); }
  static Vec sub(Vec a, Vec b) { return _mm512_sub_epi16(a, b); }
  static Vec min(Vec a, Vec b) { return _mm512_min_epu16(a, b); }
  static Vec select(Vec lanes, int bit, Vec if_clear, Vec if_set) {
    return _mm512_mask_blend_epi16(_mm512_test_epi16_mask(lanes, set1(bit)), if_clear, if_set);
  }
  // Two words a vector: the even states' decisions, then the odd ones', bit l for lane l.
  static void decide(Vec even, Vec m1, Vec odd, Vec m3, uint32_t* words) {
    words[0] = _mm512_cmpeq_epi16_mask(even, m1);
    words[1] = _mm512_cmpeq_epi16_mask(odd, m3);
  }
  static unsigned decision_bit(unsigned lane, unsigned odd) { return lane + 32 * odd; }
  static void store_interleaved(uint16_t* at, Vec even, Vec odd) {
    store(at, _mm512_permutex2var_epi16(even, load(kInterleaveFirst), odd));
    store(at + kLanes, _mm512_permutex2var_epi16(even, load(kInterleaveSecond), odd));
  }
  static uint32_t tail_decide(Vec best, Vec m1) { return _mm512_cmpeq_epi16_mask(best, m1); }
  static unsigned tail_bit(unsigned lane) { return lane; }
  // Through memory, a few times a decode: GCC 12's 512-bit extracts, casts and
  // shuffles warn (-Wmaybe-uninitialized) of their own undefined lanes.
  static int smallest(Vec value) {
    alignas(64) uint16_t lanes[kLanes];
    store(lanes, value);
    int least = lanes[0];
    for (int l = 1; l < kLanes; ++l) least = lanes[l] < least ? lanes[l] : least;
    return least;
  }
};

}  // namespace

void decode_avx512(const uint8_t* symbols, int message_bits, uint16_t* metrics, uint32_t* decisions,
                   uint32_t* tail_decisions, uint8_t* bits) {
  trellis::decode<Avx512>(symbols, message_bits, metrics, decisions, tail_decisions, bits);
}

}  // namespace gs::viterbi615
