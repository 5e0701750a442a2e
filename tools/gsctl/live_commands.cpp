#include "live_commands.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <set>
#include <mutex>
#include <thread>

#include "cli/cli.h"
#include "gs/link/channel.h"
#include "gs/transport/participant.h"
#include "gs/transport/topics.h"

namespace gs {

const char* const kNoiseUsage =
    "usage: gsctl noise --p P [options]\n"
    "  Changes the running channel proxy's channel from its next frame; waits until the proxy\n"
    "  reports it in force. Exit status: 0 in force; 1 no proxy, or not confirmed; 2 on bad input.\n"
    "  --p P            the mean flip probability, in [0, 0.5] (required)\n"
    "  --model M        bsc, gilbert_elliott, fading or erasure (default bsc)\n"
    "  --burst BITS     gilbert_elliott: mean length of a bad spell (default 32)\n"
    "  --depth D        fading: how far p swings (default 0.1)\n"
    "  --period STEPS   fading: steps per fade cycle (default 64)\n"
    "  --seed N         the noise seed from now on (default 1)\n"
    "  --timeout-ms MS  how long to wait for the proxy, and for its confirmation (default 5000)\n"
    "  --domain D       the run's DDS domain (default $GS_DOMAIN, else 0)\n"
    "  --dds V          fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n";

const char* const kStatsUsage =
    "usage: gsctl stats [options]\n"
    "  Each scout's frames, bits, flipped bits, bit error rate, voted frames, check failures and\n"
    "  V, as the proxy and the scouts publish them. Waits until the proxy and every scout have\n"
    "  reported (discovery takes a few seconds on Fast DDS), then listens a while longer.\n"
    "  Exit status: 0; 1 when nothing is heard; 2 on bad input.\n"
    "  --timeout-ms MS  how long to wait for every report (default 10000; then it shows what came)\n"
    "  --watch          print the table again every --every-ms (in place on a terminal) until Ctrl-C,\n"
    "                   with each scout's bit error rate and frames per second since the last table\n"
    "                   (between the proxy's reports, every 500 ms; with none new, the last again)\n"
    "  --every-ms MS    --watch: how often (default 1000)\n"
    "  --count N        --watch: stop after N tables (default 0: until Ctrl-C)\n"
    "  --listen-ms MS   how long to listen after it (default 1500)\n"
    "  --domain D       the run's DDS domain (default $GS_DOMAIN, else 0)\n"
    "  --dds V          fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n";

const char* const kLsUsage =
    "usage: gsctl ls [options]\n"
    "  What DDS discovery finds on the domain (the DCPS built-in topics): every participant\n"
    "  (GUID prefix and name: guidescout's processes name theirs \"PROGRAM pid N\"), then each\n"
    "  topic with its type names and the participants that write and read it.\n"
    "  Exit status: 0; 1 when no participant is found; 2 on bad input.\n"
    "  --listen-ms MS   how long discovery runs at least (default 3000; Fast DDS needs a few s)\n"
    "  --settle-ms MS   then until it has found nothing new for this long (default 1000), at\n"
    "                   most 10 x --listen-ms: a loaded machine discovers endpoints late\n"
    "  --domain D       the DDS domain (default $GS_DOMAIN, else 0)\n"
    "  --dds V          fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n";

void use_launch_profiles() {
  const std::string dds = std::string(GS_SOURCE_DIR) + "/launch/dds/";
  setenv("CYCLONEDDS_URI", ("file://" + dds + "cyclone_lo.xml").c_str(), 0);  // 0: the caller's own stand
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", (dds + "fastdds_lo.xml").c_str(), 0);
}

namespace {

using Clock = std::chrono::steady_clock;

struct Target {
  std::string vendor;
  int domain = 0;
};

Target target_from(const cli::Args& args) {
  Target t;
  try {
    t.vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  // As launch/run: the flag, else $GS_DOMAIN, so a shell that exported it for the run
  // reaches the same domain.
  if (args.value("domain") || !std::getenv("GS_DOMAIN"))
    t.domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  else
    t.domain = static_cast<int>(cli::parse_integer(std::getenv("GS_DOMAIN"), "$GS_DOMAIN", 0, 232));
  return t;
}

template <class Pred>
bool poll(Pred done, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Discovery after at least `listen`, once nothing new has come for `settle` (at most
// 10 x listen): a fixed window lists whatever a busy machine had found by then.
transport::Discovery settled_discovery(transport::Participant& dds, std::chrono::milliseconds listen,
                                       std::chrono::milliseconds settle) {
  const auto start = Clock::now();
  auto size_of = [](const transport::Discovery& d) { return d.participants.size() + d.endpoints.size(); };
  transport::Discovery found = dds.discovered();
  auto last_change = start;
  while (Clock::now() < start + 10 * listen) {
    if (Clock::now() >= start + listen && Clock::now() >= last_change + settle) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    transport::Discovery now = dds.discovered();
    if (size_of(now) != size_of(found)) last_change = Clock::now();
    found = std::move(now);
  }
  return found;
}

}  // namespace

int noise_command(int argc, char** argv, int first) {
  const cli::Args args(argc, argv, first, {"p", "model", "burst", "depth", "period", "seed", "domain", "dds", "timeout-ms"}, {});
  const Target target = target_from(args);
  wire::ChannelControl command;
  ChannelSpec spec;
  spec.model = args.value_or("model", "bsc");
  spec.p = args.real("p", 0, 0.0, 0.5);
  if (!args.value("p")) throw cli::UsageError("--p is required");
  spec.burst = args.real("burst", spec.burst, 1.0, 1e9);
  spec.depth = args.real("depth", spec.depth, 0.0, 0.5);
  spec.period = static_cast<int>(args.integer("period", spec.period, 1, 1000000000));
  std::string wanted;
  try {
    wanted = make_channel(spec)->describe();
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--") + e.what());
  }
  command.model = spec.model;
  command.p = spec.p;
  command.burst = spec.burst;
  command.depth = spec.depth;
  command.period = static_cast<uint32_t>(spec.period);
  command.seed = static_cast<uint64_t>(args.integer("seed", 1, 0, INT64_MAX));
  const auto timeout = std::chrono::milliseconds(args.integer("timeout-ms", 5000, 1, 600000));
  // Any value unlike the last command's will do; the clock gives one.
  command.sequence = static_cast<uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count());

  auto dds = transport::open_participant(target.vendor, target.domain);
  auto writer = dds->writer<wire::ChannelControl>(topics::kChannelControl, topics::channel_control_qos());
  std::mutex mutex;
  std::string in_force;
  auto stats = dds->subscribe<wire::ChannelStats>(topics::kChannelStats, topics::stats_qos(),
                                                  [&](const wire::ChannelStats& s) {
                                                    std::lock_guard<std::mutex> lock(mutex);
                                                    in_force = s.model;
                                                  });
  if (!poll([&] { return writer.matched() >= 1; }, timeout)) {
    std::fprintf(stderr, "gsctl noise: no channel proxy on domain %d (%s) within %lld ms\n", target.domain,
                 target.vendor.c_str(), static_cast<long long>(timeout.count()));
    return 1;
  }
  writer.write(command);
  // The proxy's statistics name the channel in force: wait until they show ours.
  const bool confirmed = poll(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return in_force == wanted;
      },
      timeout);
  if (!confirmed) {
    std::fprintf(stderr, "gsctl noise: sent %s, but the proxy did not report it within %lld ms\n", wanted.c_str(),
                 static_cast<long long>(timeout.count()));
    return 1;
  }
  std::printf("channel now %s (noise seed %llu)\n", wanted.c_str(), static_cast<unsigned long long>(command.seed));
  return 0;
}

namespace {

using ChannelRows = std::map<int, wire::ChannelStats>;
using ScoutRows = std::map<int, wire::ScoutStats>;

// One scout's link over the last interval between two of the proxy's reports.
struct Interval {
  double ber = 0;
  double frames_per_second = 0;
};
using Intervals = std::map<int, Interval>;

// The table, a row per scout; with `recent` (--watch), also each scout's bit error
// rate and frames per second over its last interval.
void print_stats(const ChannelRows& channel, const ScoutRows& scouts, const Intervals* recent) {
  std::printf("%-6s %-16s %10s %12s %12s %10s %10s %10s %8s %4s", "scout", "channel", "frames", "bits", "flipped",
              "BER", "voted", "failed", "failed%", "V");
  std::printf(recent ? " %10s %9s\n" : "\n", "BER now", "frames/s");
  std::map<int, bool> ids;
  for (const auto& [id, s] : channel) ids[id] = true;
  for (const auto& [id, s] : scouts) ids[id] = true;
  for (const auto& [id, unused] : ids) {
    const auto c = channel.count(id) ? channel.at(id) : wire::ChannelStats{};
    const auto s = scouts.count(id) ? scouts.at(id) : wire::ScoutStats{};
    const double ber = c.bits ? static_cast<double>(c.flipped) / static_cast<double>(c.bits) : 0;
    const double fail = s.frames ? static_cast<double>(s.check_failures) / static_cast<double>(s.frames) : 0;
    std::printf("%-6d %-16s %10llu %12llu %12llu %10.6f %10llu %10llu %7.1f%% %4u", id, c.model.c_str(),
                static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.bits),
                static_cast<unsigned long long>(c.flipped), ber,
                static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.check_failures),
                100 * fail, s.copies);
    if (!recent) {
      std::printf("\n");
      continue;
    }
    const Interval r = recent->count(id) ? recent->at(id) : Interval{};
    std::printf(" %10.6f %9.0f\n", r.ber, r.frames_per_second);
  }
}

// A proxy report and when it came.
struct Report {
  wire::ChannelStats stats;
  Clock::time_point at;
};

// The interval from report `p` to the newer `c` of the same scout.
Interval between(const Report& p, const Report& c) {
  const bool same_run = c.stats.frames >= p.stats.frames;  // a restarted proxy counts from zero again
  const auto since = [&](uint64_t now, uint64_t then) { return static_cast<double>(same_run ? now - then : now); };
  const double bits = since(c.stats.bits, p.stats.bits), flipped = since(c.stats.flipped, p.stats.flipped);
  const double seconds = std::chrono::duration<double>(c.at - p.at).count();
  return {bits > 0 ? flipped / bits : 0, seconds > 0 ? since(c.stats.frames, p.stats.frames) / seconds : 0};
}

std::atomic<bool> g_watching{true};
extern "C" void stop_watching(int) { g_watching.store(false); }

// The proxy's and the scouts' statistics as they come, on DDS threads.
class StatsListener {
 public:
  explicit StatsListener(transport::Participant& dds)
      : channel_sub_(dds.subscribe<wire::ChannelStats>(topics::kChannelStats, topics::stats_qos(),
                                                       [this](const wire::ChannelStats& s) { take(s); })),
        scout_sub_(dds.subscribe<wire::ScoutStats>(topics::kScoutStats, topics::stats_qos(),
                                                   [this](const wire::ScoutStats& s) {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     scouts_[s.scout] = s;
                                                   })) {}

  // Discovery reaches each publisher at its own time (seconds apart on Fast DDS): wait
  // until every scout the proxy reports has reported too, and the other way round.
  // False when nothing at all came in `timeout`.
  bool wait_for_everyone(std::chrono::milliseconds timeout) {
    poll(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          if (channel_.size() != scouts_.size() || channel_.empty()) return false;
          for (const auto& [id, unused] : channel_)
            if (!scouts_.count(id)) return false;
          return true;
        },
        timeout);
    std::lock_guard<std::mutex> lock(mutex_);
    return !channel_.empty() || !scouts_.empty();
  }

  void print_once() {
    std::lock_guard<std::mutex> lock(mutex_);
    print_stats(channel_, scouts_, nullptr);
  }

  // The table again every `every`, in place on a terminal, until Ctrl-C or `count`
  // tables (0: no end). Each scout's rates run from the report the last table used to
  // the newest one, by the times they came: a table with no new report shows the last
  // interval again, not a zero (the proxy reports every 500 ms, as often as a table
  // may be asked for).
  void watch(const Target& target, std::chrono::milliseconds every, long count) {
    std::signal(SIGINT, stop_watching);
    std::signal(SIGTERM, stop_watching);
    const bool terminal = isatty(STDOUT_FILENO);
    poll(  // two reports of each scout, so the first table has an interval too
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          return prior_.size() == latest_.size();
        },
        std::chrono::milliseconds(2000));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      measured_ = latest_;
    }
    for (long shown = 0; g_watching.load() && (count == 0 || shown < count); ++shown) {
      for (auto waited = std::chrono::milliseconds(0); waited < every && g_watching.load();
           waited += std::chrono::milliseconds(50))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard<std::mutex> lock(mutex_);
      measure();
      if (terminal) std::printf("\033[H\033[2J");
      std::printf("gsctl stats --watch: domain %d (%s), every %lld ms (Ctrl-C to stop)\n", target.domain,
                  target.vendor.c_str(), static_cast<long long>(every.count()));
      print_stats(channel_, scouts_, &recent_);
      std::printf("\n");
      std::fflush(stdout);
    }
  }

 private:
  void take(const wire::ChannelStats& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    channel_[s.scout] = s;
    if (latest_.count(s.scout)) prior_[s.scout] = latest_[s.scout];
    latest_[s.scout] = {s, Clock::now()};
  }

  // Under the lock: each scout's interval since the report the last table used.
  void measure() {
    for (const auto& [id, report] : latest_) {
      const auto from = measured_.find(id);
      if (from != measured_.end() && from->second.at != report.at) recent_[id] = between(from->second, report);
      else if (!recent_.count(id) && prior_.count(id)) recent_[id] = between(prior_.at(id), report);  // the first table
      measured_[id] = report;
    }
  }

  std::mutex mutex_;
  ChannelRows channel_;
  ScoutRows scouts_;
  std::map<int, Report> latest_, prior_;  // each scout's newest report and the one before, with when they came
  std::map<int, Report> measured_;        // the report each scout's last interval ends at
  Intervals recent_;
  // Last: no callback runs once they are gone, before the maps are.
  std::unique_ptr<transport::Subscription> channel_sub_, scout_sub_;
};

}  // namespace

int stats_command(int argc, char** argv, int first) {
  const cli::Args args(argc, argv, first, {"domain", "dds", "listen-ms", "timeout-ms", "every-ms", "count"}, {"watch"});
  const Target target = target_from(args);
  const auto listen = std::chrono::milliseconds(args.integer("listen-ms", 1500, 1, 600000));
  const auto timeout = std::chrono::milliseconds(args.integer("timeout-ms", 10000, 1, 600000));
  const auto every = std::chrono::milliseconds(args.integer("every-ms", 1000, 50, 600000));
  const long count = args.integer("count", 0, 0, 1000000000);
  auto dds = transport::open_participant(target.vendor, target.domain);
  StatsListener stats(*dds);
  if (!stats.wait_for_everyone(timeout)) {
    std::fprintf(stderr, "gsctl stats: nothing heard on domain %d (%s) in %lld ms\n", target.domain,
                 target.vendor.c_str(), static_cast<long long>(timeout.count()));
    return 1;
  }
  if (args.flag("watch")) {
    stats.watch(target, every, count);
    return 0;
  }
  std::this_thread::sleep_for(listen);
  stats.print_once();
  return 0;
}

int ls_command(int argc, char** argv, int first) {
  const cli::Args args(argc, argv, first, {"domain", "dds", "listen-ms", "settle-ms"}, {});
  const Target target = target_from(args);
  const auto listen = std::chrono::milliseconds(args.integer("listen-ms", 3000, 1, 600000));
  const auto settle = std::chrono::milliseconds(args.integer("settle-ms", 1000, 0, 600000));
  auto dds = transport::open_participant(target.vendor, target.domain);
  const auto start = Clock::now();
  const transport::Discovery found = settled_discovery(*dds, listen, settle);
  if (found.participants.empty()) {  // the time it listened, settling included
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
    std::fprintf(stderr, "gsctl ls: no participant found on domain %d (%s) in %lld ms\n", target.domain,
                 target.vendor.c_str(), static_cast<long long>(waited.count()));
    return 1;
  }
  std::map<std::string, std::string> names;  // GUID prefix -> name
  std::printf("participants on domain %d (%s, seen by gsctl):\n", target.domain, target.vendor.c_str());
  for (const auto& p : found.participants) {
    names[p.guid] = p.name.empty() ? p.guid : p.name;
    std::printf("  %s  %s\n", p.guid.c_str(), p.name.empty() ? "(no name)" : p.name.c_str());
  }
  // topic -> (types, writers, readers), each a sorted list of names
  struct Topic {
    std::set<std::string> types;
    std::multiset<std::string> writers, readers;
  };
  std::map<std::string, Topic> topics;
  for (const auto& e : found.endpoints) {
    Topic& t = topics[e.topic];
    t.types.insert(e.type);
    const std::string who = names.count(e.participant) ? names[e.participant] : e.participant;
    (e.writer ? t.writers : t.readers).insert(who);
  }
  std::printf("topics:\n");
  auto list = [](const std::multiset<std::string>& who) {
    std::string out;
    for (const auto& w : who) out += (out.empty() ? "" : ", ") + w;
    return out.empty() ? std::string("none") : out;
  };
  for (const auto& [name, t] : topics) {
    std::string types;
    for (const auto& type : t.types) types += (types.empty() ? "" : " | ") + type;
    std::printf("  %s  [%s]\n    writers (%zu): %s\n    readers (%zu): %s\n", name.c_str(), types.c_str(),
                t.writers.size(), list(t.writers).c_str(), t.readers.size(), list(t.readers).c_str());
  }
  return 0;
}

}  // namespace gs
