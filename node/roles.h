#pragma once
// Who says READY: each process's role id on the control topic (scouts use their id, 1..M).
#include <cstdint>

#include "gs/transport/wire.h"

namespace gs::node {

constexpr uint16_t kRoleGuide = 0;
constexpr uint16_t kRoleProxy = 900;
constexpr uint16_t kRoleEnvServer = 901;

inline wire::EpisodeControl ready(uint16_t role) {
  wire::EpisodeControl c;
  c.kind = static_cast<uint8_t>(wire::ControlKind::Ready);
  c.sender = role;
  return c;
}

}  // namespace gs::node
