#pragma once
// Every topic of a run (gs/transport/topics.h) with its wire type, QoS and how
// many writers the run's processes put on it: what gs-record subscribes to, and
// how it knows it has found every writer before the episodes start.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gs/transport/participant.h"

namespace gs::record {

// The processes of a run that write, as launch/run names them.
enum class Party { EnvServer, Guide, Proxy, Scouts };
// "env_server", "guide", "channel_proxy", "scouts"; parse_party throws std::invalid_argument.
const char* party_name(Party p);
Party parse_party(const std::string& name);
// A comma-separated list of parties ("env_server,guide"); empty or unknown names throw.
std::set<Party> parse_parties(const std::string& list);
std::string party_names(const std::set<Party>& parties);  // "env_server, guide"

struct RunTopic {
  std::string name;
  transport::WireType type;
  transport::TopicQos qos;
  std::map<Party, int> writers;  // how many writers each party puts on it
  int writers_but(const std::set<Party>& left_out) const;
};

// A run of `scouts` scouts; `belief` (mode belief) adds the scouts' feedback topics'
// writers. The topics are the same in every mode, so a recording's channels are too.
std::vector<RunTopic> run_topics(int scouts, bool belief);

}  // namespace gs::record
