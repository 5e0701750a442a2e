// A scout's whole receive path on arbitrary copies: vote, check, decode, recover,
// remember, over a scripted episode of several steps, on arbitrary world shapes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gs/link/codec.h"
#include "gs/link/vote.h"
#include "gs/scout/recoverer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  gs::WorldSpec shape{gs::Scenario::FindingTreat, 2 + data[0] % 20, 1 + data[1] % 4, 1 + data[2] % 4, {}};
  if (!gs::validate(shape).empty()) return 0;
  const gs::FrameLayout layout{shape.field_count(), gs::Check::Crc8};
  gs::MessageRecoverer recoverer(shape, data[3] % shape.scouts, {1 + data[0] % 25, 1 + data[1] % 5});
  size_t at = 4;
  auto next = [&] { return at < size ? data[at++] : uint8_t{0}; };
  for (int step = 0; step < 8 && at < size; ++step) {
    const int count = 1 + next() % 11;
    std::vector<gs::BitFrame> copies(static_cast<size_t>(count));
    for (auto& c : copies)
      for (int i = 0; i < layout.frame_bits(); i += 8) c.append(next(), 8);
    gs::BitFrame voted;
    gs::majority_vote(copies.data(), count, voted);
    gs::Message m;
    gs::decode_frame(layout, voted, m);
    const gs::Fields used = recoverer.recover(m);
    recoverer.remember(used, m.verdict != gs::Verdict::Failed, gs::action_from_index(next() % gs::kActionCount));
  }
  return 0;
}
