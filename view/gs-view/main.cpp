// gs-view: a live view of a run. Subscribes to the view topics (the true state and
// what each scout made of it, in viewed episodes), the statistics and the channel
// control, and serves them on localhost: a page (GET /) and the Foxglove WebSocket
// protocol (/ws), which Foxglove or Lichtblick open as a live source and the page
// itself speaks. A client's message on gs/channel/control is published as a
// ChannelControl, as gsctl noise does.
#include <thread>

#include "cli/main_guard.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"
#include "gs/view/view_server.h"
#include "process.h"

namespace gs::view {
extern const char* const kPage;
}

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-view --config FILE [options]\n"
    "  Serves a live view of the run on the domain: http://127.0.0.1:PORT/ (the grid, each scout's\n"
    "  decoded state over the true one, BER, check failures, V, lock, the channel, steps/s, mean\n"
    "  steps; the noise from the browser) and the Foxglove WebSocket protocol on ws://127.0.0.1:PORT/ws.\n"
    "  The env server and scouts publish the view topics with --view-every N (launch/run --view).\n"
    "  Topics: reads gs/view/world, gs/view/scout, gs/channel/stats, gs/scout/stats, gs/run/stats,\n"
    "  gs/channel/control; writes gs/channel/control (from a client).\n"
    "  Exit status: 0 on a signal, 1 on a failure (the port taken), 2 on bad input.\n"
    "options:\n"
    "  --port P         the port (default 8765; 0: a free one, printed)\n"
    "  --listen ADDR    the address to listen on (default 127.0.0.1: this host only; another lets other\n"
    "                   hosts in)\n") + node::kCommonUsage;

struct ViewTopic {
  std::string topic;
  transport::WireType type;
  transport::TopicQos qos;
};

std::vector<ViewTopic> view_topics() {
  using W = transport::WireType;
  return {{topics::kViewWorld, W::WorldState, topics::stats_qos()},
          {topics::kViewScout, W::ScoutView, topics::stats_qos()},
          {topics::kChannelStats, W::ChannelStats, topics::stats_qos()},
          {topics::kScoutStats, W::ScoutStats, topics::stats_qos()},
          {topics::kRunStats, W::RunStats, topics::stats_qos()},
          {topics::kChannelControl, W::ChannelControl, topics::channel_control_qos()}};
}

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::map<std::string, std::string> world_metadata(const node::Options& o) {
  const WorldSpec& w = o.config.world;
  return {{"scenario", scenario_name(w.scenario)}, {"grid", std::to_string(w.grid)},
          {"scouts", std::to_string(w.scouts)},     {"items", std::to_string(w.items)},
          {"mode", mode_name(o.mode)},              {"config", o.config.source}};
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"port", "listen"}), node::flag_names());
  const node::Options o = node::parse_options(args);
  view::ServerSettings settings;
  settings.port = static_cast<int>(args.integer("port", 8765, 0, 65535));
  settings.listen = args.value_or("listen", "127.0.0.1");
  settings.metadata = world_metadata(o);
  std::vector<view::Channel> channels;
  const auto topics = view_topics();
  for (size_t i = 0; i < topics.size(); ++i)
    channels.push_back({static_cast<uint32_t>(i), topics[i].topic, record::schema_name(topics[i].type),
                        record::json_schema(topics[i].type)});
  auto dds = node::open_dds("gs-view", o);
  auto noise = dds->writer<wire::ChannelControl>(topics::kChannelControl, topics::channel_control_qos());
  view::ViewServer server(settings, channels, view::kPage, [&](const view::ClientPublish& p) {
    if (p.topic != topics::kChannelControl)
      return node::log("a client published on %s: only %s is taken", p.topic.c_str(), topics::kChannelControl.c_str());
    try {
      const auto command = record::from_json<wire::ChannelControl>(p.payload);
      noise.write(command);
      node::log("channel control %u from a client: %s p %g", command.sequence, command.model.c_str(), command.p);
    } catch (const std::invalid_argument& e) {
      node::log("a client's channel control refused: %s", e.what());
    }
  });
  std::vector<std::unique_ptr<transport::Subscription>> subs;
  for (size_t i = 0; i < topics.size(); ++i)
    subs.push_back(record::with_wire_type(topics[i].type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      return dds->subscribe<T>(topics[i].topic, topics[i].qos, [&server, i](const T& sample) {
        server.publish(static_cast<uint32_t>(i), now_ns(), record::to_json(sample));
      });
    }));
  node::log("serving http://%s:%d/ (the Foxglove WebSocket protocol on /ws)", settings.listen.c_str(), server.port());
  while (!node::signalled()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  node::log("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-view", kUsage.c_str()}, argc, argv, run); }
