#pragma once
// Every topic of the system, with its QoS: the one place both are defined.
// docs/PROTOCOL.md lists them with who writes and who reads each.
#include <string>

#include "gs/transport/participant.h"

namespace gs::topics {

// The link: raw frames. The guide writes tx; only the channel proxy reads it and
// writes each scout's rx. Reliable: loss is the channel model's job, not DDS's.
inline const std::string kLinkTx = "gs/link/tx";
inline std::string link_rx(int scout_id) { return "gs/link/rx/" + std::to_string(scout_id); }
// Lockstep data: env server -> guide, scouts -> env server, scouts -> guide.
inline const std::string kWorldState = "gs/world/state";
inline const std::string kScoutAction = "gs/scout/action";
inline const std::string kCopyAdjust = "gs/link/copy_adjust";
// A belief scout's feedback to its peers, one topic per scout: no process reads a
// topic it writes, so no write delivers locally into a reader that another DDS
// thread is delivering to (a lock-order inversion under the inbox's lock).
inline std::string link_feedback(int scout_id) { return "gs/link/feedback/" + std::to_string(scout_id); }
// Control: episodes and readiness (late joiners see them), the channel, statistics.
inline const std::string kEpisodeControl = "gs/episode/control";
// The run's start (its first START) and end (SHUTDOWN), for the processes that take
// no part in episodes: the guide and the proxy read this, not kEpisodeControl, so an
// episode's boundary (a NEXT) is one datagram per scout, not one per process.
inline const std::string kRunControl = "gs/run/control";
inline const std::string kChannelControl = "gs/channel/control";
inline const std::string kChannelStats = "gs/channel/stats";
inline const std::string kScoutStats = "gs/scout/stats";
// The live view's (gs-view): the true state and what each scout made of it at each
// step of the viewed episodes (every --view-every-th), and the run's progress.
inline const std::string kViewWorld = "gs/view/world";
inline const std::string kViewScout = "gs/view/scout";
inline const std::string kRunStats = "gs/run/stats";

inline transport::TopicQos data_qos() { return {true, false, 64}; }
inline transport::TopicQos control_qos() { return {true, true, 64}; }
inline transport::TopicQos channel_control_qos() { return {true, true, 1}; }
inline transport::TopicQos stats_qos() { return {false, false, 8}; }

}  // namespace gs::topics
