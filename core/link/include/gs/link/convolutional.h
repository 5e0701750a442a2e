#pragma once
// A real channel code: the rate-1/6, constraint-length-15 convolutional code of
// Cassini (free distance 56), encoded here and decoded by maximum-likelihood
// (Viterbi) with soft inputs, giving bit for bit the message Debian's libfec gives.
// libfec and the SIMD code stay in the .cpp files.
#include <memory>
#include <vector>

#include "gs/link/bits.h"

namespace gs {

struct ConvolutionalCode {
  static constexpr int kRate = 6;         // coded bits per message bit
  static constexpr int kConstraint = 15;  // K: the encoder remembers K - 1 = 14 bits
  static constexpr int kFreeDistance = 56;

  // A message of n bits is followed by K - 1 zeros (the tail that ends the trellis
  // in state 0), so it becomes (n + K - 1) * 6 coded bits.
  static int coded_bits(int message_bits) { return (message_bits + kConstraint - 1) * kRate; }
  static void encode(const BitFrame& message, BitFrame& coded);
};

// Which implementation runs the full trellis: libfec's portable C, the AVX2 one or
// the AVX-512BW one (same metrics, same ties, so the same message). Chosen at run
// time from the CPU, the widest it has; GS_VITERBI=portable, avx2 or avx512 forces
// one (tests, benchmarks), and refuses one the CPU lacks.
enum class ViterbiTrellis { Portable, Avx2, Avx512 };

class ViterbiDecoder {
 public:
  // Throws std::invalid_argument below 1 bit, or when the decoder's memory (about
  // 2 KiB of decisions per message bit) cannot be had.
  explicit ViterbiDecoder(int message_bits);
  ~ViterbiDecoder();
  ViterbiDecoder(const ViterbiDecoder&) = delete;
  ViterbiDecoder& operator=(const ViterbiDecoder&) = delete;

  int message_bits() const { return message_bits_; }
  ViterbiTrellis trellis() const { return trellis_; }
  static bool available(ViterbiTrellis trellis);

  // soft[i] is the evidence that coded bit i is a 1: received ones minus received
  // zeros over its repetitions (sums of such votes across frames are fine). Writes
  // the most likely message: a certified shortcut when it holds, else the trellis.
  void decode(const int* soft, BitFrame& message);

  // The pieces decode() is made of, for tests and benchmarks. Soft votes become
  // libfec's 8-bit symbols (0 a sure 0, 255 a sure 1), scaled to the largest vote.
  static void quantise(const int* soft, int count, unsigned char* symbols);
  // A greedy codeword, returned only when a bound proves it is the trellis's answer.
  bool decode_certified(const unsigned char* symbols, BitFrame& message) const;
  void decode_trellis(const unsigned char* symbols, ViterbiTrellis trellis, BitFrame& message);

 private:
  struct SimdWorkspace;
  void* libfec();  // created on first use: only the portable trellis needs it

  int message_bits_;
  ViterbiTrellis trellis_;
  void* fec_ = nullptr;
  std::unique_ptr<SimdWorkspace> simd_;
  std::vector<unsigned char> symbols_, decoded_;
};

}  // namespace gs
