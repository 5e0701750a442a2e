#pragma once
// The coded link end to end, as both ends derive it: compact state frame (with its
// CRC-16) -> convolutional code -> repeated and interleaved over the channel
// frame. The guide encodes with it; a scout reads votes back through it.
#include "gs/link/bits.h"
#include "gs/link/compact.h"
#include "gs/link/convolutional.h"
#include "gs/link/spreader.h"

namespace gs {

class CodedLink {
 public:
  // Throws std::invalid_argument when the codeword does not fit channel_bits.
  CodedLink(const CompactLayout& layout, int channel_bits, bool interleave = true);

  const CompactLayout& layout() const { return layout_; }
  int coded_bits() const { return spreader_.coded_bits(); }
  int channel_bits() const { return spreader_.channel_bits(); }

  // The codeword of a state: compact frame, then the convolutional code.
  void codeword(const Fields& observation, int items_in_play, BitFrame& coded);
  void spread(const BitFrame& coded, BitFrame& channel) const { spreader_.spread(coded, channel); }
  // Adds one received channel frame's votes to soft[0 .. coded_bits()).
  void gather(const BitFrame& channel, int* soft) const { spreader_.gather(channel, soft); }

 private:
  CompactLayout layout_;
  Spreader spreader_;
  BitFrame compact_;
};

}  // namespace gs
