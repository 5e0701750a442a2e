#include "process.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <thread>

#include "gs/base/rng.h"

namespace gs::node {

namespace {

std::string g_name = "gs";
std::atomic<bool> g_signalled{false};
std::mutex g_wake_mutex;
std::function<void()> g_wake_on_signal;  // under g_wake_mutex

}  // namespace

const char* const kCommonUsage =
    "options every process takes:\n"
    "  --config FILE   the run's config (required)\n"
    "  --mode M        norm, noised, crc, checksum, random, belief, coded (default crc)\n"
    "  --p P           the channel's flip probability (default the config's channel.p)\n"
    "  --seed N        the run's evaluation seed: worlds and policies (default the config's seeds.eval;\n"
    "                  not a scout's: its policy seed comes in START)\n"
    "  --domain D      the DDS domain, 0..232 (default 0)\n"
    "  --dds V         fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --tap FILE      record every sample this process writes into FILE (launch/run --record merges them)\n"
    "  --train         a training run (launch/run --train): the mode, channel and seeds are the config's\n"
    "                  train: and seeds: sections' (no --mode, --p, --seed)\n"
    "  --help, --version\n";

std::set<std::string> option_names(std::set<std::string> own) {
  for (const char* name : {"config", "mode", "p", "seed", "domain", "dds", "tap"}) own.insert(name);
  return own;
}

std::set<std::string> flag_names() { return {"train"}; }

namespace {

// A training run's link and seeds, from the config alone: the same as gs-train's.
void training_options(const cli::Args& args, Options& o) {
  for (const char* given : {"mode", "p", "seed"})
    if (args.value(given))
      throw cli::UsageError(std::string("--") + given + ": not with --train (a training run's mode, p and seed are "
                            "the config's train: and seeds: sections')");
  const Config& c = o.config;
  if (c.train.method != TrainMethod::Dqn)
    throw cli::UsageError(c.source + ": train.method: " + train_method_name(c.train.method) +
                          " trains in one process (gs-train); over DDS the scouts learn by dqn");
  if (c.seeds.learners == LearnerSeeds::Invertible)
    throw cli::UsageError(c.source + ": seeds.learners: invertible: each scout would be given a seed from which "
                          "seeds.train, and so every training world, can be computed; train over DDS with one_way "
                          "(the default)");
  o.train = true;
  o.mode = train_mode(c.train);
  if (c.train.channel.enabled) o.channel = c.train.channel.channel;
  o.p = mode_p(o.mode, o.channel.p);
  o.seed = c.seeds.train;
  o.noise_seed = train_noise_seed(c.seeds.noise);
}

}  // namespace

Options parse_options(const cli::Args& args) {
  Options o;
  o.config = load_config(args.required("config"));
  o.channel = o.config.channel;
  o.noise_seed = o.config.seeds.noise;
  if (args.flag("train")) {
    training_options(args, o);
  } else {
    const std::string mode = args.value_or("mode", "crc");
    if (!parse_mode(mode, o.mode))
      throw cli::UsageError("--mode: '" + mode + "' is not a mode (" + mode_names() + ")");
    o.p = mode_p(o.mode, args.real("p", o.config.channel.p, 0.0, 0.5));
    o.seed = static_cast<uint64_t>(args.integer("seed", static_cast<long>(o.config.seeds.eval), 0, INT64_MAX));
  }
  o.domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  o.tap = args.value_or("tap", "");
  try {
    o.vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  return o;
}

void init_log(const std::string& name) {
  g_name = name;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
}

void log(const char* format, ...) {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  tm local{};
  localtime_r(&now.tv_sec, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &local);
  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof message, format, args);
  va_end(args);
  std::printf("%s.%03ld [%s] %s\n", stamp, now.tv_nsec / 1000000, g_name.c_str(), message);
}

void handle_termination(std::function<void()> on_signal) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, f = std::move(on_signal)] {
    int signal = 0;
    sigwait(&set, &signal);
    log("%s: stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
    f();
  }).detach();
}

std::unique_ptr<transport::Participant> open_dds(const std::string& program, const Options& o) {
  init_log(program);
  handle_termination([] {
    g_signalled = true;
    std::lock_guard<std::mutex> lock(g_wake_mutex);
    if (g_wake_on_signal) g_wake_on_signal();
  });
  auto dds = transport::open_participant(o.vendor, o.domain);
  log("vendor %s, domain %d, config %s, mode %s, p %g, model %s", dds->vendor(), o.domain, o.config.source.c_str(),
      mode_name(o.mode), o.p, o.config.model_dir.c_str());
  return dds;
}

bool signalled() { return g_signalled; }

void wake_on_signal(std::function<void()> wake) {
  std::lock_guard<std::mutex> lock(g_wake_mutex);
  g_wake_on_signal = std::move(wake);
}

}  // namespace gs::node
