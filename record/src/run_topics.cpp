#include "gs/record/run_topics.h"

#include <algorithm>
#include <stdexcept>

#include "gs/transport/topics.h"

namespace gs::record {

const char* party_name(Party p) {
  switch (p) {
    case Party::EnvServer: return "env_server";
    case Party::Guide: return "guide";
    case Party::Proxy: return "channel_proxy";
    case Party::Scouts: return "scouts";
  }
  return "?";
}

Party parse_party(const std::string& name) {
  for (Party p : {Party::EnvServer, Party::Guide, Party::Proxy, Party::Scouts})
    if (name == party_name(p)) return p;
  throw std::invalid_argument("'" + name + "' is not env_server, guide, channel_proxy or scouts");
}

std::set<Party> parse_parties(const std::string& list) {
  std::set<Party> out;
  for (size_t at = 0; at <= list.size();) {
    const size_t comma = std::min(list.find(',', at), list.size());
    out.insert(parse_party(list.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

std::string party_names(const std::set<Party>& parties) {
  std::string out;
  for (Party p : parties) out += (out.empty() ? "" : ", ") + std::string(party_name(p));
  return out;
}

int RunTopic::writers_but(const std::set<Party>& left_out) const {
  int n = 0;
  for (const auto& [party, count] : writers)
    if (!left_out.count(party)) n += count;
  return n;
}

std::vector<RunTopic> run_topics(int scouts, bool belief) {
  using W = transport::WireType;
  using P = Party;
  std::vector<RunTopic> t = {
      {topics::kWorldState, W::WorldState, topics::data_qos(), {{P::EnvServer, 1}}},
      {topics::kLinkTx, W::LinkFrame, topics::data_qos(), {{P::Guide, 1}}},
  };
  for (int i = 1; i <= scouts; ++i) t.push_back({topics::link_rx(i), W::LinkFrame, topics::data_qos(), {{P::Proxy, 1}}});
  for (int i = 1; i <= scouts; ++i)
    t.push_back({topics::link_feedback(i), W::CopyAdjust, topics::data_qos(), {{P::Scouts, belief ? 1 : 0}}});
  t.push_back({topics::kScoutAction, W::ScoutAction, topics::data_qos(), {{P::Scouts, scouts}}});
  t.push_back({topics::kCopyAdjust, W::CopyAdjust, topics::data_qos(), {{P::Scouts, scouts}}});
  // READY from the guide, the proxy and each scout; START, NEXT, END and SHUTDOWN from the env server.
  t.push_back({topics::kEpisodeControl, W::EpisodeControl, topics::control_qos(),
               {{P::EnvServer, 1}, {P::Guide, 1}, {P::Proxy, 1}, {P::Scouts, scouts}}});
  // The run's START and SHUTDOWN again, for the guide and the proxy.
  t.push_back({topics::kRunControl, W::EpisodeControl, topics::control_qos(), {{P::EnvServer, 1}}});
  t.push_back({topics::kChannelControl, W::ChannelControl, topics::channel_control_qos(), {}});  // gsctl noise, when used
  t.push_back({topics::kChannelStats, W::ChannelStats, topics::stats_qos(), {{P::Proxy, 1}}});
  t.push_back({topics::kScoutStats, W::ScoutStats, topics::stats_qos(), {{P::Scouts, scouts}}});
  // The live view's: written in viewed episodes only (launch/run --view), the run's progress always.
  t.push_back({topics::kViewWorld, W::WorldState, topics::stats_qos(), {{P::EnvServer, 1}}});
  t.push_back({topics::kViewScout, W::ScoutView, topics::stats_qos(), {{P::Scouts, scouts}}});
  t.push_back({topics::kRunStats, W::RunStats, topics::stats_qos(), {{P::EnvServer, 1}}});
  return t;
}

}  // namespace gs::record
