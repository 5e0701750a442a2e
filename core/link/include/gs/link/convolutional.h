#pragma once
// A real channel code: the rate-1/6, constraint-length-15 convolutional code of
// Cassini (free distance 56), encoded here and decoded by maximum-likelihood
// (Viterbi) with soft inputs in libfec, Debian's libfec-dev. libfec stays in the .cpp.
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

class ViterbiDecoder {
 public:
  explicit ViterbiDecoder(int message_bits);  // throws std::invalid_argument outside [1, 512]
  ~ViterbiDecoder();
  ViterbiDecoder(const ViterbiDecoder&) = delete;
  ViterbiDecoder& operator=(const ViterbiDecoder&) = delete;

  int message_bits() const { return message_bits_; }
  // soft[i] is the evidence that coded bit i is a 1: received ones minus received
  // zeros over its repetitions (sums of such votes across frames are fine). Writes
  // the most likely message.
  void decode(const int* soft, BitFrame& message);

 private:
  bool read_agreeing(const int* soft, BitFrame& message) const;
  int message_bits_;
  void* fec_;
  std::vector<unsigned char> symbols_, decoded_;
};

}  // namespace gs
