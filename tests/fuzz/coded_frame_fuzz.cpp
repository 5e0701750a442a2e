// Any bytes as what a belief scout takes in: V blocks with erasure marks, gathered
// into votes, Viterbi-decoded and read as a compact frame; and the same bytes as a
// compact frame directly. Bad input may be refused; it must never crash.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gs/link/coded_link.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const gs::CompactLayout layout{2 + data[0] % 12, 1 + data[1] % 4, 1 + data[2] % 4};
  const int block_bits = 8 * (1 + data[0] % 16);
  const int copies = 1 + data[1] % (gs::BitFrame::kMaxBits / block_bits);
  gs::CodedLink link(layout, block_bits, copies);
  size_t at = 3;
  auto next = [&] { return at < size ? data[at++] : uint8_t{0}; };
  std::vector<gs::BitFrame> blocks(static_cast<size_t>(copies)), erased(static_cast<size_t>(copies));
  for (int c = 0; c < copies; ++c)
    for (int i = 0; i < block_bits; i += 8) {
      blocks[static_cast<size_t>(c)].append(next(), 8);
      erased[static_cast<size_t>(c)].append(next() & next(), 8);
    }
  std::vector<int> soft(static_cast<size_t>(link.coded_bits()), 0);
  link.gather(blocks.data(), erased.data(), copies, soft.data());
  gs::ViterbiDecoder decoder(layout.frame_bits());
  gs::BitFrame message;
  decoder.decode(soft.data(), message);
  gs::CompactState state;
  (void)gs::decode_compact(layout, message, state);
  gs::BitFrame raw;
  for (size_t i = 3; i < size && raw.size() < layout.frame_bits(); ++i) raw.append(data[i], 1);
  if (raw.size() == layout.frame_bits()) (void)gs::decode_compact(layout, raw, state);
  return 0;
}
