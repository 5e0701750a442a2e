#pragma once
// The two vendor backends, as the factory sees them: nothing vendor-specific here.
#include <memory>

#include "gs/transport/participant.h"

namespace gs::transport {

std::unique_ptr<Participant> open_fastdds(int domain);     // fastdds/participant.cpp
std::unique_ptr<Participant> open_cyclonedds(int domain);  // cyclonedds/participant.cpp

}  // namespace gs::transport
