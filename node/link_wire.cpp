#include "link_wire.h"

#include <algorithm>

#include "gs/link/vote.h"

namespace gs {

namespace {

void pack_bits(const BitFrame* frames, int count, std::vector<uint8_t>& out) {
  const int bits = frames[0].size();
  const size_t total = static_cast<size_t>(count) * static_cast<size_t>(bits);
  out.assign((total + 7) / 8, 0);
  size_t pos = 0;
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < bits; ++i, ++pos)
      if (frames[c].bit(i)) out[pos / 8] |= static_cast<uint8_t>(0x80U >> (pos % 8));
}

void unpack_bits(const std::vector<uint8_t>& bytes, int count, int bits, std::vector<BitFrame>& out) {
  if (out.size() < static_cast<size_t>(count)) out.resize(static_cast<size_t>(count));
  size_t pos = 0;
  for (int c = 0; c < count; ++c) {
    BitFrame& f = out[static_cast<size_t>(c)];
    f.clear();
    for (int i = 0; i < bits; i += 8) {
      const int n = std::min(8, bits - i);
      unsigned byte = 0;
      for (int k = 0; k < n; ++k, ++pos) byte = (byte << 1) | ((bytes[pos / 8] >> (7 - pos % 8)) & 1U);
      f.append(byte, n);
    }
  }
}

}  // namespace

void pack_copies(const BitFrame* copies, int count, wire::LinkFrame& out, const BitFrame* erased) {
  out.copies = static_cast<uint8_t>(count);
  out.bit_length = static_cast<uint16_t>(copies[0].size());
  pack_bits(copies, count, out.bits);
  if (erased) pack_bits(erased, count, out.erased);
  else out.erased.clear();
}

std::string unpack_copies(const wire::LinkFrame& frame, int expected_bits, std::vector<BitFrame>& copies,
                          std::vector<BitFrame>* erased) {
  if (frame.copies < 1 || frame.copies > kMaxCopies)
    return "copies " + std::to_string(frame.copies) + ", expected 1 to " + std::to_string(kMaxCopies);
  if (frame.bit_length != expected_bits)
    return "bit_length " + std::to_string(frame.bit_length) + ", expected " + std::to_string(expected_bits);
  const size_t total = static_cast<size_t>(frame.copies) * frame.bit_length;
  if (frame.bits.size() != (total + 7) / 8)
    return "bits holds " + std::to_string(frame.bits.size()) + " bytes, " + std::to_string(frame.copies) + " copies of " +
           std::to_string(frame.bit_length) + " bits need " + std::to_string((total + 7) / 8);
  if (!frame.erased.empty() && frame.erased.size() != frame.bits.size())
    return "erased holds " + std::to_string(frame.erased.size()) + " bytes, bits " + std::to_string(frame.bits.size());
  unpack_bits(frame.bits, frame.copies, frame.bit_length, copies);
  if (erased) {
    if (frame.erased.empty()) erased->clear();
    else unpack_bits(frame.erased, frame.copies, frame.bit_length, *erased);
  }
  return "";
}

}  // namespace gs
