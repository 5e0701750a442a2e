// gs-scout --id N: the scout node (node/scout_node.h) on DDS. It takes no --seed
// and links no world: what it knows comes in on its receive topic and in START.
#include "cli/main_guard.h"
#include "learner_plugin.h"
#include "model_folder/model_folder.h"
#include "process.h"
#include "scout_node.h"

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-scout --config FILE --id I [options]\n"
    "  A scout: takes the noisy copies of its frame, decodes (vote, check, recoverer; or\n"
    "  belief), acts with its network. It never sees the world state.\n"
    "  Topics: reads gs/link/rx/<I>, gs/link/feedback/<peers>, gs/episode/control; writes\n"
    "  gs/scout/action, gs/link/copy_adjust, gs/link/feedback/<I>, gs/scout/stats.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --id I           this scout's id, 1..scouts (required)\n"
    "  --stats-ms MS    how often it publishes ScoutStats (default 500)\n"
    "  --erasure-ms MS  a frame this late is taken as lost (default 1500; 8000 with --train, where acting\n"
    "                   on a late frame's erasure would part the run from gs-train's)\n"
    "  --peer-ms MS     belief: a peer's feedback this late is taken as unchanged (default 1000)\n"
    "  --view-every N   every N-th episode, what it made of each frame goes to gs/view/scout (default 0: none)\n"
    "  --out DIR        training (--train): its network goes to DIR/scout<I>.safetensors when it stops\n"
    "  --checkpoint F   training: its learner's checkpoint, written every --checkpoint-every episodes\n"
    "                   (default 1000) and when it stops; a scout started on an existing F resumes from it\n") +
                           node::kCommonUsage;

std::set<std::string> scout_options() {
  auto names = node::option_names({"id", "stats-ms", "erasure-ms", "peer-ms", "out", "checkpoint", "checkpoint-every",
                                    "view-every"});
  names.erase("seed");  // its policy seed comes in START, one-way from the run's
  return names;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, scout_options(), node::flag_names());
  const node::Options o = node::parse_options(args);
  const int scouts = o.config.world.scouts;
  if (!args.value("id")) throw cli::UsageError("--id is required (1 to " + std::to_string(scouts) + ")");
  node::ScoutSettings s;
  s.shape = o.config.world;
  s.link = o.config.link;
  s.mode = o.mode;
  s.p = o.p;
  s.id = static_cast<int>(args.integer("id", 0, 1, scouts));
  if (mode_needs_model(o.mode) && !o.train) s.nets = load_model(o.config.model_dir, scouts);
  s.stats_every = std::chrono::milliseconds(args.integer("stats-ms", 500, 10, 600000));
  s.erasure_after = std::chrono::milliseconds(args.integer("erasure-ms", o.train ? 8000 : 1500, 1, 600000));
  s.peer_timeout = std::chrono::milliseconds(args.integer("peer-ms", 1000, 1, 600000));
  s.view_every = args.integer("view-every", 0, 0, 100000000);
  if (o.train) {
    if (!args.value("out") || !args.value("checkpoint")) throw cli::UsageError("--train needs --out and --checkpoint");
    s.learner = node::load_dqn_scout_learner(o.config, s.id, {*args.value("checkpoint"),
                                                        model_folder::scout_path(*args.value("out"), s.id), true});
    s.checkpoint_every = args.integer("checkpoint-every", 1000, 1, 100000000);
  }
  auto dds = node::open_dds("gs-scout-" + std::to_string(s.id), o);
  node::ScoutNode scout(std::move(s));
  return node::run_on_dds(scout, *dds, o.tap).value_or(0);
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-scout", kUsage.c_str()}, argc, argv, run); }
