#include "gs/record/run_topics.h"

#include "gs/transport/topics.h"

namespace gs::record {

std::vector<RunTopic> run_topics(int scouts, bool belief) {
  using W = transport::WireType;
  std::vector<RunTopic> t = {
      {topics::kWorldState, W::WorldState, topics::data_qos(), 0, 1},
      {topics::kLinkTx, W::LinkFrame, topics::data_qos(), 1, 0},
  };
  for (int i = 1; i <= scouts; ++i) t.push_back({topics::link_rx(i), W::LinkFrame, topics::data_qos(), 1, 0});
  for (int i = 1; i <= scouts; ++i)
    t.push_back({topics::link_feedback(i), W::CopyAdjust, topics::data_qos(), belief ? 1 : 0, 0});
  t.push_back({topics::kScoutAction, W::ScoutAction, topics::data_qos(), scouts, 0});
  t.push_back({topics::kCopyAdjust, W::CopyAdjust, topics::data_qos(), scouts, 0});
  // READY from the guide, the proxy and each scout; START, END and SHUTDOWN from the env server.
  t.push_back({topics::kEpisodeControl, W::EpisodeControl, topics::control_qos(), scouts + 2, 1});
  t.push_back({topics::kChannelControl, W::ChannelControl, topics::channel_control_qos(), 0, 0});  // gsctl noise, when used
  t.push_back({topics::kChannelStats, W::ChannelStats, topics::stats_qos(), 1, 0});
  t.push_back({topics::kScoutStats, W::ScoutStats, topics::stats_qos(), scouts, 0});
  return t;
}

}  // namespace gs::record
