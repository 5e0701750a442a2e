#pragma once
// gs-record's two sources of a recording: the taps a run's processes wrote (--merge),
// and the live run, subscribed to over DDS.
#include <string>

#include "cli/cli.h"
#include "gs/config/config.h"
#include "gs/sim/modes.h"

namespace gs::record_cli {

// --merge: the tap files (the positional arguments) into `out`, in time order.
int merge_taps(const cli::Args& args, const Config& config, EvalMode mode, const std::string& out);
// Every topic of the running system into `out` (nothing with --discard) until the
// env server's SHUTDOWN, SIGINT or SIGTERM.
int record_live(const cli::Args& args, const Config& config, EvalMode mode, const std::string& out, bool discard);

}  // namespace gs::record_cli
