#pragma once
// From a WireType value to its C++ type: code written once as a generic lambda
// serves all eight wire types (subscribing, writing, encoding).
#include <stdexcept>
#include <string>

#include "gs/transport/participant.h"

namespace gs::record {

// Calls f with a null pointer of the wire type `type` names, returns what f returns.
template <class F>
auto with_wire_type(transport::WireType type, F&& f) {
  using W = transport::WireType;
  switch (type) {
    case W::LinkFrame: return f(static_cast<wire::LinkFrame*>(nullptr));
    case W::WorldState: return f(static_cast<wire::WorldState*>(nullptr));
    case W::ScoutAction: return f(static_cast<wire::ScoutAction*>(nullptr));
    case W::CopyAdjust: return f(static_cast<wire::CopyAdjust*>(nullptr));
    case W::EpisodeControl: return f(static_cast<wire::EpisodeControl*>(nullptr));
    case W::ChannelControl: return f(static_cast<wire::ChannelControl*>(nullptr));
    case W::ChannelStats: return f(static_cast<wire::ChannelStats*>(nullptr));
    case W::ScoutStats: return f(static_cast<wire::ScoutStats*>(nullptr));
  }
  throw std::invalid_argument("unknown wire type " + std::to_string(static_cast<int>(type)));
}

}  // namespace gs::record
