#pragma once
// What binds a node to DDS in its own process (the DDS driver): the common options,
// a log with the process's name, termination signals, and run_on_dds, which makes
// the node's ports into writers and readers, waits until each has its peers, and
// then hands the node its samples and timer ticks one at a time.
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "cli/cli.h"
#include "gs/config/config.h"
#include "gs/sim/modes.h"
#include "gs/transport/participant.h"
#include "machine.h"

namespace gs::node {

// Options every process takes: --config FILE --mode M [--p P] [--seed N]
// [--domain D] [--dds fastdds|cyclonedds]. A scout takes no --seed.
// With --train (a training run, launch/run --train) the mode, the channel and the
// seeds are the config's train: and seeds: sections', as gs-train takes them.
struct Options {
  Config config;        // as the file says (what a training run writes back as config.yaml)
  bool train = false;
  EvalMode mode = EvalMode::Crc;
  ChannelSpec channel;  // the channel the run goes through (training: train.channel's)
  double p = 0;         // its p, as the mode runs it (norm: 0)
  uint64_t seed = 1;    // the worlds' seed: the evaluation seed (training: seeds.train)
  uint64_t noise_seed = 1;  // NoiseKey::seed (training: train_noise_seed of seeds.noise, as gs-train's)
  int domain = 0;
  std::string vendor;
  std::string tap;  // --tap FILE: record every sample this process writes (launch/run --record)
};
std::set<std::string> option_names(std::set<std::string> own);  // own plus the common ones
std::set<std::string> flag_names();                              // the common flags: --train
extern const char* const kCommonUsage;                            // the common options as --help lists them
Options parse_options(const cli::Args& args);

// printf-style lines on stdout, line-buffered, prefixed "[name] ".
void init_log(const std::string& name);
void log(const char* format, ...) __attribute__((format(printf, 1, 2)));

// Blocks SIGINT and SIGTERM in this thread (call before creating a participant:
// DDS threads inherit the mask) and starts a thread that waits for them and then
// calls on_signal once.
void handle_termination(std::function<void()> on_signal);

// Starts the log as `program`, blocks SIGINT and SIGTERM (before any DDS thread
// starts: they inherit the mask) for a thread that waits for them, and opens the
// participant the options name.
std::unique_ptr<transport::Participant> open_dds(const std::string& program, const Options& o);
// Whether open_dds's signal thread has seen SIGINT or SIGTERM.
bool signalled();
// What open_dds's signal thread calls after it sets signalled(): one at a time (a
// later call replaces it; an empty function removes it), never after this returns.
void wake_on_signal(std::function<void()> wake);

// Runs `node` on `dds` until it finishes (its exit code) or a signal comes (nullopt);
// 3 when its ports found no peers in `match_timeout`. With a tap path, every sample the
// node writes (and those of its tap_reads in-ports) is recorded there (record/tap.h).
std::optional<int> run_on_dds(Node& node, transport::Participant& dds, const std::string& tap = "",
                              std::chrono::seconds match_timeout = std::chrono::seconds(60));

}  // namespace gs::node
