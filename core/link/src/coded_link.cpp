#include "gs/link/coded_link.h"

#include <stdexcept>
#include <string>

namespace gs {

CodedLink::CodedLink(const CompactLayout& layout, int block_bits, int max_copies, bool interleave)
    : layout_(layout), coded_bits_(ConvolutionalCode::coded_bits(layout.frame_bits())), block_bits_(block_bits) {
  if (block_bits < 1) throw std::invalid_argument("coded link: block_bits " + std::to_string(block_bits) + ", must be at least 1");
  if (max_copies < 1) throw std::invalid_argument("coded link: max_copies " + std::to_string(max_copies) + ", must be at least 1");
  for (int v = 1; v <= max_copies; ++v) spreaders_.emplace_back(coded_bits_, v * block_bits, interleave);
}

const Spreader& CodedLink::spreader(int copies) const {
  if (copies < 1 || copies > max_copies())
    throw std::invalid_argument("coded link: " + std::to_string(copies) + " blocks, not 1 to " + std::to_string(max_copies()));
  return spreaders_[static_cast<size_t>(copies - 1)];
}

void CodedLink::codeword(const Fields& observation, int items_in_play, BitFrame& coded) {
  encode_compact(layout_, observation, items_in_play, compact_);
  ConvolutionalCode::encode(compact_, coded);
}

void CodedLink::spread(const BitFrame& coded, int copies, BitFrame* out) {
  spreader(copies).spread(coded, channel_);
  for (int c = 0; c < copies; ++c) {
    out[c].clear();
    for (int i = 0; i < block_bits_; i += 64) {
      const int n = std::min(64, block_bits_ - i);
      out[c].append(channel_.read(c * block_bits_ + i, n), n);
    }
  }
}

void CodedLink::gather(const BitFrame* blocks, const BitFrame* erased, int copies, int* soft) const {
  const Spreader& s = spreader(copies);
  for (int c = 0; c < copies; ++c) {
    if (blocks[c].size() != block_bits_)
      throw std::invalid_argument("coded link: block of " + std::to_string(blocks[c].size()) + " bits, expected " +
                                  std::to_string(block_bits_));
    for (int i = 0; i < block_bits_; ++i)
      if (!erased || !erased[c].bit(i)) soft[s.source(c * block_bits_ + i)] += blocks[c].bit(i) ? 1 : -1;
  }
}

}  // namespace gs
