// Any bytes as a received frame: as bits for the codec (every layout and check),
// as a bit string for BitFrame::parse, and as a wire LinkFrame for unpack_copies.
// Bad input may be refused; it must never crash or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gs/link/bits.h"
#include "gs/link/codec.h"
#include "link_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const int fields = 2 * (1 + data[0] % 31);
  const gs::Check check = static_cast<gs::Check>(data[1] % 3);
  const gs::FrameLayout layout{fields, check};
  gs::BitFrame frame;
  for (size_t i = 2; i < size && frame.size() + 8 <= gs::BitFrame::kMaxBits; ++i) frame.append(data[i], 8);
  gs::Message message;
  try {
    gs::decode_frame(layout, frame, message);
  } catch (const std::invalid_argument&) {
  }
  try {
    gs::BitFrame::parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::invalid_argument&) {
  }
  gs::wire::LinkFrame wire;
  wire.copies = data[0];
  wire.bit_length = static_cast<uint16_t>(data[1] | (data[2] << 8));
  wire.bits.assign(data + 3 < data + size ? data + 3 : data + size, data + size);
  std::vector<gs::BitFrame> copies, erased;
  (void)gs::unpack_copies(wire, layout.frame_bits(), copies);
  (void)gs::unpack_copies(wire, wire.bit_length, copies);
  wire.erased.assign(wire.bits.rbegin(), wire.bits.rend());  // erasure marks of the right length
  (void)gs::unpack_copies(wire, wire.bit_length, copies, &erased);
  if (!wire.erased.empty()) wire.erased.pop_back();
  (void)gs::unpack_copies(wire, wire.bit_length, copies, &erased);
  return 0;
}
