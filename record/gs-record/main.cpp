// gs-record: every topic of a running system into one MCAP file (JSON messages
// with a JSON Schema per wire type), for Foxglove, any MCAP reader, and gs-replay.
// From the live run over DDS (live.cpp) or from its processes' taps (merge.cpp).
#include "cli/cli.h"
#include "cli/main_guard.h"
#include "gs/config/config.h"
#include "gs/sim/modes.h"
#include "sources.h"

namespace gs {
namespace {

const char* const kUsage =
    "usage: gs-record --out FILE.mcap --config FILE [options]\n"
    "       gs-record --merge --out FILE.mcap --config FILE [--mode M] TAP...\n"
    "  Records every topic of a run into one MCAP file: a JSON Schema per wire type (encoding\n"
    "  jsonschema), a channel per topic, each sample JSON-encoded (messageEncoding json) with\n"
    "  log time = publish time = its receive time (ns since the epoch; no sample carries a time\n"
    "  of its own). Written to FILE.mcap.tmp and renamed to FILE.mcap when it stops: on the env\n"
    "  server's SHUTDOWN (after --linger-ms), on SIGINT or SIGTERM. launch/run --record starts it.\n"
    "  Topics: reads gs/world/state, gs/link/tx, gs/link/rx/<i>, gs/link/feedback/<i>,\n"
    "  gs/scout/action, gs/link/copy_adjust, gs/episode/control, gs/run/control,\n"
    "  gs/channel/control, gs/channel/stats, gs/scout/stats (i = 1..scouts of the config);\n"
    "  writes nothing.\n"
    "  At the end it says whether every state and action of each episode that ended is in the\n"
    "  file (the END messages give the counts).\n"
    "  Exit status: 0 the file is written; 1 an error (the file cannot be written); 2 bad input.\n"
    "  --out FILE        the MCAP file to write (required unless --discard)\n"
    "  --merge TAP...    instead of subscribing, merge the taps of a run's processes (their --tap\n"
    "                    files: every sample each wrote, stamped when it wrote it) into FILE.mcap,\n"
    "                    in time order; launch/run --record does this at the run's end\n"
    "  --discard         receive everything, write nothing: what the DDS side of recording\n"
    "                    costs a run (bench/record_bench.py)\n"
    "  --config FILE     the run's config: its scout count (required)\n"
    "  --mode M          the run's mode: belief scouts also write gs/link/feedback/<i> (default crc)\n"
    "  --ready-file F    written once every writer of the run but --later's is matched and\n"
    "                    --settle-ms have passed (launch/run starts that party then; default none)\n"
    "  --later P[,P...]  the parties started after the ready file: env_server, guide,\n"
    "                    channel_proxy, scouts (default scouts; a replay into scouts waits for\n"
    "                    theirs alone with --later env_server,guide,channel_proxy)\n"
    "  --settle-ms MS    how long to wait after matching before the ready file: a match seen\n"
    "                    here may not yet be seen by the writer, which delivers only once it is\n"
    "                    (default 500)\n"
    "  --linger-ms MS    how long to go on recording after SHUTDOWN (default 300)\n"
    "  --repair-ms MS    and how much longer while an ended episode lacks states or actions:\n"
    "                    a lost packet comes again at the writer's next heartbeat, 3 s apart\n"
    "                    on Fast DDS (default 4000)\n"
    "  --progress-s S    a progress line every S seconds (default 10)\n"
    "  --domain D        the run's DDS domain (default 0)\n"
    "  --dds V           fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --help, --version\n";

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       {"out", "config", "mode", "ready-file", "later", "settle-ms", "linger-ms", "repair-ms",
                        "progress-s", "domain", "dds"},
                       {"discard", "merge"});
  const bool discard = args.flag("discard");
  const std::string out = discard ? args.value_or("out", "") : args.required("out");
  const Config config = load_config(args.required("config"));
  EvalMode mode = EvalMode::Crc;
  if (!parse_mode(args.value_or("mode", "crc"), mode))
    throw cli::UsageError("--mode: '" + args.value_or("mode", "") + "' is not a mode");
  if (args.flag("merge")) return record_cli::merge_taps(args, config, mode, out);
  return record_cli::record_live(args, config, mode, out, discard);
}

}  // namespace
}  // namespace gs

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-record", gs::kUsage}, argc, argv, gs::run); }
