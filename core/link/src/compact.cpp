#include "gs/link/compact.h"

#include <stdexcept>
#include <string>

#include "gs/link/crc.h"

namespace gs {

int CompactLayout::cell_bits() const {
  const int codes = grid * grid + 1;
  int bits = 1;
  while ((1 << bits) < codes) ++bits;
  return bits;
}

void encode_compact(const CompactLayout& layout, const Fields& observation, int items_in_play, BitFrame& out) {
  const int all = 1 + layout.scouts + layout.items;
  if (static_cast<int>(observation.size()) != 2 * all)
    throw std::invalid_argument("encode_compact: " + std::to_string(observation.size()) + " fields for " +
                                std::to_string(all) + " entities");
  if (items_in_play < 0 || items_in_play > layout.items)
    throw std::invalid_argument("encode_compact: items_in_play " + std::to_string(items_in_play) + " outside [0, " +
                                std::to_string(layout.items) + "]");
  const int in_play = 1 + layout.scouts + items_in_play;
  const int bits = layout.cell_bits();
  const int first = layout.scouts_only ? 1 : 0, last = layout.scouts_only ? 1 + layout.scouts : all;
  out.clear();
  for (int e = first; e < last; ++e) {
    const auto row = observation[static_cast<size_t>(2 * e)], col = observation[static_cast<size_t>(2 * e + 1)];
    const int index = e < in_play ? row * layout.grid + col : layout.grid * layout.grid;
    out.append(static_cast<uint64_t>(index), bits);
  }
  out.append(crc16_bits(out, 0, out.size()), CompactLayout::kCheckBits);
}

bool decode_compact(const CompactLayout& layout, const BitFrame& frame, CompactState& out) {
  if (frame.size() != layout.frame_bits())
    throw std::invalid_argument("decode_compact: " + std::to_string(frame.size()) + " bits, expected " +
                                std::to_string(layout.frame_bits()));
  const int payload = layout.payload_bits();
  if (frame.read(payload, CompactLayout::kCheckBits) != crc16_bits(frame, 0, payload)) return false;
  const int bits = layout.cell_bits(), cells = layout.grid * layout.grid;
  const int agents = 1 + layout.scouts;
  const int first = layout.scouts_only ? 1 : 0;  // the entity the frame's first index names
  out.fields.assign(static_cast<size_t>(2 * (1 + layout.scouts + layout.items)), 0);
  out.items_in_play = 0;
  for (int k = 0; k < layout.entities(); ++k) {
    const int e = first + k;
    const auto index = static_cast<int>(frame.read(k * bits, bits));
    if (index > cells) return false;
    if (index == cells) {
      if (e < agents) return false;  // every agent is always on the grid
      continue;
    }
    if (e >= agents && e != agents + out.items_in_play) return false;  // items in play come first
    if (e >= agents) ++out.items_in_play;
    out.fields[static_cast<size_t>(2 * e)] = static_cast<uint8_t>(index / layout.grid);
    out.fields[static_cast<size_t>(2 * e + 1)] = static_cast<uint8_t>(index % layout.grid);
  }
  return true;
}

}  // namespace gs
