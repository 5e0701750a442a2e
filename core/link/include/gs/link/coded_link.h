#pragma once
// The coded link end to end, as both ends derive it: compact state frame (with its
// CRC-16) -> convolutional code -> spread over V blocks of block_bits each (V x
// block_bits channel bits: the codeword repeated, or punctured when shorter, and
// interleaved). The guide encodes with it; a scout reads votes back through it.
// Blocks are the paper's frame size, so V counts channel bits as the paper's V does.
#include <memory>
#include <vector>

#include "gs/link/bits.h"
#include "gs/link/compact.h"
#include "gs/link/convolutional.h"
#include "gs/link/spreader.h"

namespace gs {

class CodedLink {
 public:
  // Throws std::invalid_argument when block_bits or max_copies is out of range.
  CodedLink(const CompactLayout& layout, int block_bits, int max_copies, bool interleave = true);

  const CompactLayout& layout() const { return layout_; }
  int coded_bits() const { return coded_bits_; }
  int block_bits() const { return block_bits_; }
  int max_copies() const { return static_cast<int>(spreaders_.size()); }

  // The codeword of a state: compact frame, then the convolutional code.
  void codeword(const Fields& observation, int items_in_play, BitFrame& coded);
  // The codeword over `copies` blocks, out[0 .. copies).
  void spread(const BitFrame& coded, int copies, BitFrame* out);
  // Adds the received blocks' votes to soft[0 .. coded_bits()); an erased bit
  // (erased[c], when given) votes neither way.
  void gather(const BitFrame* blocks, const BitFrame* erased, int copies, int* soft) const;

 private:
  const Spreader& spreader(int copies) const;

  CompactLayout layout_;
  int coded_bits_;
  int block_bits_;
  std::vector<Spreader> spreaders_;  // [V - 1]: over V blocks
  BitFrame compact_, channel_;
};

}  // namespace gs
