#pragma once
// Compact source coding: the guide's observation as one cell index per entity
// (guide, scouts, items in play) instead of a byte per coordinate, and no reward
// (a deployed scout does not learn), then a CRC-16. FindingTreat's state is 25 bits
// instead of 88; docs/PROTOCOL.md draws the layout.
#include "gs/base/spec.h"
#include "gs/link/bits.h"

namespace gs {

struct CompactLayout {
  int grid = 5;
  int scouts = 2;
  int items = 2;
  // A tracking frame: the scouts' cells only. Once every scout knows the episode's
  // state, the guide and the items (static, or eaten where the rules say) need not
  // be sent again; the moving scouts are what a frame must tell apart.
  bool scouts_only = false;

  static CompactLayout of(const WorldSpec& w) { return {w.grid, w.scouts, w.items, false}; }
  static CompactLayout tracking(const WorldSpec& w) { return {w.grid, w.scouts, w.items, true}; }
  // ceil(log2(K*K + 1)) bits per cell: index K*K says "no item here" (an eaten
  // treat's slot), so a frame also tells how many items are still in play.
  int cell_bits() const;
  int entities() const { return scouts_only ? scouts : 1 + scouts + items; }
  int payload_bits() const { return entities() * cell_bits(); }
  static constexpr int kCheckBits = 16;
  int frame_bits() const { return payload_bits() + kCheckBits; }
};

// What a compact frame says: the observation laid out as World::observe lays it
// (eaten items' slots dropped, the tail zero-filled) and how many items remain. A
// tracking frame fills the scouts' fields only.
struct CompactState {
  Fields fields;
  int items_in_play = 0;
};

// Appends the frame to `out` (cleared first).
void encode_compact(const CompactLayout& layout, const Fields& observation, int items_in_play, BitFrame& out);
// Reads a frame of layout.frame_bits() bits. False when the CRC fails or the frame
// names a cell off the grid or a gap before an item: nothing a guide would send.
bool decode_compact(const CompactLayout& layout, const BitFrame& frame, CompactState& out);

}  // namespace gs
