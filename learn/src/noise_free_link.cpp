#include "gs/learn/noise_free_link.h"

#include <memory>

namespace gs {

NoiseFreeLink::NoiseFreeLink(const WorldSpec& spec)
    : layout_{spec.field_count(), Check::Crc8}, guide_(layout_, std::make_unique<FixedCopies>(1)) {}

void NoiseFreeLink::receive(const World& world, int reward, Message& out) {
  world.observe(observation_);
  decode_frame(layout_, guide_.frames({observation_, reward, world.items_in_play()})[0], out);
}

}  // namespace gs
