// gs-guide: the guide node (node/guide_node.h) on DDS. The team's V is kept in
// --copies-state: a restarted guide goes on with it.
#include "cli/main_guard.h"
#include "copies_state_file.h"
#include "guide_node.h"
#include "process.h"

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-guide --config FILE [options]\n"
    "  Encodes each world state as the mode's frame and sends V copies of it.\n"
    "  Topics: reads gs/world/state, gs/link/copy_adjust, gs/run/control; writes gs/link/tx.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --adjust-timeout-ms MS  how long frame t waits for every scout's CopyAdjust of frame t-1 (default 1000;\n"
    "                          5000 with --train)\n"
    "  --copies-state FILE     keeps the team's last V adjust there and takes it back on start\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"adjust-timeout-ms", "copies-state"}), node::flag_names());
  const node::Options o = node::parse_options(args);
  node::GuideSettings s{o.config.world, o.config.link, o.mode, o.p,
                        std::chrono::milliseconds(args.integer("adjust-timeout-ms", o.train ? 5000 : 1000, 1, 600000))};
  auto dds = node::open_dds("gs-guide", o);
  std::unique_ptr<node::CopiesStateFile> memory;
  if (const auto path = args.value("copies-state")) memory = std::make_unique<node::CopiesStateFile>(*path);
  node::GuideNode guide(s, memory.get());
  return node::run_on_dds(guide, *dds, o.tap).value_or(0);
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-guide", kUsage.c_str()}, argc, argv, run); }
