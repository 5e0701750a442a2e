#pragma once
// Every topic of a run (gs/transport/topics.h) with its wire type, QoS and how
// many writers the run's processes put on it: what gs-record subscribes to, and
// how it knows it has found every writer before the episodes start.
#include <string>
#include <vector>

#include "gs/transport/participant.h"

namespace gs::record {

struct RunTopic {
  std::string name;
  transport::WireType type;
  transport::TopicQos qos;
  int writers = 0;             // by the guide, the proxy and the scouts
  int env_server_writers = 0;  // by the env server (gs/world/state, gs/episode/control)
};

// A run of `scouts` scouts; `belief` (mode belief) adds the scouts' feedback topics'
// writers. The topics are the same in every mode, so a recording's channels are too.
std::vector<RunTopic> run_topics(int scouts, bool belief);

}  // namespace gs::record
