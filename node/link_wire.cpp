#include "link_wire.h"

#include <algorithm>

#include "gs/link/vote.h"

namespace gs {

void pack_copies(const BitFrame* copies, int count, wire::LinkFrame& out) {
  const int bits = copies[0].size();
  out.copies = static_cast<uint8_t>(count);
  out.bit_length = static_cast<uint16_t>(bits);
  const size_t total = static_cast<size_t>(count) * static_cast<size_t>(bits);
  out.bits.assign((total + 7) / 8, 0);
  size_t pos = 0;
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < bits; ++i, ++pos)
      if (copies[c].bit(i)) out.bits[pos / 8] |= static_cast<uint8_t>(0x80U >> (pos % 8));
}

std::string unpack_copies(const wire::LinkFrame& frame, int expected_bits, std::vector<BitFrame>& copies) {
  if (frame.copies < 1 || frame.copies > kMaxCopies)
    return "copies " + std::to_string(frame.copies) + ", expected 1 to " + std::to_string(kMaxCopies);
  if (frame.bit_length > BitFrame::kMaxBits)
    return "bit_length " + std::to_string(frame.bit_length) + ", at most " + std::to_string(BitFrame::kMaxBits);
  if (frame.bit_length != expected_bits)
    return "bit_length " + std::to_string(frame.bit_length) + ", expected " + std::to_string(expected_bits);
  const size_t total = static_cast<size_t>(frame.copies) * frame.bit_length;
  if (frame.bits.size() != (total + 7) / 8)
    return "bits holds " + std::to_string(frame.bits.size()) + " bytes, " + std::to_string(frame.copies) + " copies of " +
           std::to_string(frame.bit_length) + " bits need " + std::to_string((total + 7) / 8);
  if (copies.size() < frame.copies) copies.resize(frame.copies);
  size_t pos = 0;
  for (int c = 0; c < frame.copies; ++c) {
    BitFrame& f = copies[static_cast<size_t>(c)];
    f.clear();
    for (int i = 0; i < frame.bit_length; i += 8) {
      const int n = std::min(8, frame.bit_length - i);
      unsigned byte = 0;
      for (int k = 0; k < n; ++k, ++pos) byte = (byte << 1) | ((frame.bits[pos / 8] >> (7 - pos % 8)) & 1U);
      f.append(byte, n);
    }
  }
  return "";
}

}  // namespace gs
