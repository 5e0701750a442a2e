#include "gs/link/coded_link.h"

#include <stdexcept>
#include <string>

namespace gs {

namespace {

int checked_coded_bits(const CompactLayout& layout, int channel_bits) {
  const int coded = ConvolutionalCode::coded_bits(layout.frame_bits());
  if (coded > channel_bits)
    throw std::invalid_argument("coded link: the codeword of a " + std::to_string(layout.frame_bits()) +
                                "-bit compact frame is " + std::to_string(coded) + " bits, more than the " +
                                std::to_string(channel_bits) + " channel bits per step");
  return coded;
}

}  // namespace

CodedLink::CodedLink(const CompactLayout& layout, int channel_bits, bool interleave)
    : layout_(layout), spreader_(checked_coded_bits(layout, channel_bits), channel_bits, interleave) {}

void CodedLink::codeword(const Fields& observation, int items_in_play, BitFrame& coded) {
  encode_compact(layout_, observation, items_in_play, compact_);
  ConvolutionalCode::encode(compact_, coded);
}

}  // namespace gs
