// gs-channel-proxy: the channel proxy node (node/proxy_node.h) on DDS. The last
// gsctl noise command is kept in --channel-state: a restarted proxy takes it back.
#include "cli/main_guard.h"
#include "channel_state_file.h"
#include "process.h"
#include "proxy_node.h"

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-channel-proxy --config FILE [options]\n"
    "  The noisy link: takes the guide's frames and publishes each scout's copies with the\n"
    "  channel's bit flips (the same counter-based noise as gs-eval); gsctl noise changes it live.\n"
    "  Topics: reads gs/link/tx, gs/run/control, gs/channel/control; writes gs/link/rx/<i>,\n"
    "  gs/channel/stats.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --stats-ms MS          how often it publishes ChannelStats (default 500)\n"
    "  --channel-state FILE   keeps the last gsctl noise command there and takes it back on start\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"stats-ms", "channel-state"}), node::flag_names());
  const node::Options o = node::parse_options(args);
  node::ProxySettings s{o.config.world, o.config.link, o.channel, o.noise_seed, o.mode,
                        std::chrono::milliseconds(args.integer("stats-ms", 500, 10, 600000))};
  s.channel.p = o.p;
  std::unique_ptr<node::ChannelStateFile> memory;
  if (const auto path = args.value("channel-state")) memory = std::make_unique<node::ChannelStateFile>(*path);
  auto dds = node::open_dds("gs-channel-proxy", o);
  node::ProxyNode proxy(s, memory.get());
  return node::run_on_dds(proxy, *dds, o.tap).value_or(0);
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-channel-proxy", kUsage.c_str()}, argc, argv, run); }
