#pragma once
// Fits a codeword of C bits to a channel frame of N bits: repeated to fill N >= C,
// punctured (coded bits left out, evenly over the trellis) when N < C, and
// interleaved. Channel bit i carries coded bit (i * s) mod C, s coprime with C and
// near C / golden ratio, so any C consecutive channel bits carry C different coded
// bits and neighbours on the channel are far apart in the trellis: a burst of
// errors costs many coded bits one vote each, not a few coded bits all theirs.
#include <cstdint>
#include <vector>

#include "gs/link/bits.h"

namespace gs {

class Spreader {
 public:
  // Throws std::invalid_argument unless coded_bits >= 1 and 1 <= channel_bits <= kMaxBits.
  Spreader(int coded_bits, int channel_bits, bool interleave = true);

  int coded_bits() const { return coded_bits_; }
  int channel_bits() const { return static_cast<int>(source_.size()); }
  int source(int channel_bit) const { return source_[static_cast<size_t>(channel_bit)]; }

  void spread(const BitFrame& coded, BitFrame& channel) const;
  // Adds each channel bit's vote (+1 for a 1, -1 for a 0) to soft[its coded bit].
  void gather(const BitFrame& channel, int* soft) const;

 private:
  int coded_bits_;
  int stride_ = 1;
  std::vector<int> source_;  // channel bit i carries coded bit source_[i]
};

}  // namespace gs
