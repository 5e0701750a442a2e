#include "gs/world/world.h"

#include <vector>

#include "gs/base/rng.h"

namespace gs {

void World::reset(uint64_t seed) {
  const WorldSpec& s = spec();
  Rng rng(seed);
  const auto cells = static_cast<uint32_t>(s.grid * s.grid);
  std::vector<uint8_t> taken(cells, 0);
  auto free_cell = [&] {
    uint32_t i = rng.uniform(cells);
    while (taken[i]) i = rng.uniform(cells);
    taken[i] = 1;
    return Cell{static_cast<uint8_t>(i / static_cast<uint32_t>(s.grid)),
                static_cast<uint8_t>(i % static_cast<uint32_t>(s.grid))};
  };
  std::vector<Cell> items(static_cast<size_t>(s.items)), scouts(static_cast<size_t>(s.scouts));
  for (auto& item : items) item = free_cell();
  const Cell guide = free_cell();
  for (auto& scout : scouts) scout = free_cell();
  // Every cell drawn is free, so the state is one place() accepts (and place() starts the episode).
  place(guide, scouts, items);
}

}  // namespace gs
