// gs-guide: the guide node (node/guide_node.h) on DDS.
#include "cli/main_guard.h"
#include "guide_node.h"
#include "process.h"

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-guide --config FILE [options]\n"
    "  Encodes each world state as the mode's frame and sends V copies of it.\n"
    "  Topics: reads gs/world/state, gs/link/copy_adjust, gs/episode/control; writes gs/link/tx.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --adjust-timeout-ms MS  how long frame t waits for every scout's CopyAdjust of frame t-1 (default 1000;\n"
    "                          5000 with --train)\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"adjust-timeout-ms"}), node::flag_names());
  const node::Options o = node::parse_options(args);
  node::GuideSettings s{o.config.world, o.config.link, o.mode, o.p,
                        std::chrono::milliseconds(args.integer("adjust-timeout-ms", o.train ? 5000 : 1000, 1, 600000))};
  auto dds = node::open_dds("gs-guide", o);
  node::GuideNode guide(s);
  return node::run_on_dds(guide, *dds, o.tap).value_or(0);
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-guide", kUsage.c_str()}, argc, argv, run); }
