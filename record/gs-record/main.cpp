// gs-record: every topic of a running system into one MCAP file (JSON messages
// with a JSON Schema per wire type), for Foxglove, any MCAP reader, and gs-replay.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <queue>
#include <set>
#include <thread>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "gs/config/config.h"
#include "gs/record/audit.h"
#include "gs/record/mcap.h"
#include "gs/record/run_topics.h"
#include "gs/record/tap.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"
#include "gs/sim/modes.h"
#include "gs/transport/topics.h"
#include "process.h"
#include "roles.h"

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
    "  gs/scout/action, gs/link/copy_adjust, gs/episode/control, gs/channel/control,\n"
    "  gs/channel/stats, gs/scout/stats (i = 1..scouts of the config); writes nothing.\n"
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

using Clock = std::chrono::steady_clock;

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// The file being written: samples from any DDS thread, one at a time.
class Recording {
 public:
  Recording(const std::string& path) : path_(path), tmp_(path + ".tmp"), out_(tmp_, std::ios::binary | std::ios::trunc) {
    if (!out_) throw std::runtime_error(tmp_ + ": cannot create");
    writer_.emplace(out_, record::Header{"guidescout", cli::version_line("gs-record")});
  }
  uint16_t channel(const record::RunTopic& t) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& schema = schemas_[static_cast<int>(t.type)];
    if (!schema) schema = writer_->add_schema(record::schema_name(t.type), "jsonschema", record::json_schema(t.type));
    // The QoS travels with the channel: gs-replay writes with the same.
    return writer_->add_channel(schema, t.name, "json",
                                {{"reliable", t.qos.reliable ? "true" : "false"},
                                 {"transient_local", t.qos.transient_local ? "true" : "false"},
                                 {"depth", std::to_string(t.qos.depth)}});
  }
  // At `time` (default: now). Log times never go back, even if the wall clock does:
  // readers expect them ordered.
  void add(uint16_t channel, const std::string& json, uint64_t time = 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    last_ = std::max(last_, time ? time : now_ns());
    writer_->write(channel, last_, last_, json);
  }
  // The summary and footer, then the rename: a reader never sees half a file.
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    writer_->close();
    out_.close();
    if (!out_) throw std::runtime_error(tmp_ + ": cannot write");
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw std::runtime_error(tmp_ + ": cannot rename to " + path_);
  }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  std::mutex mutex_;
  std::optional<record::McapWriter> writer_;
  std::map<int, uint16_t> schemas_;
  uint64_t last_ = 0;
  bool closed_ = false;
};

struct Stop {
  std::mutex mutex;
  std::condition_variable cv;
  bool signalled = false;
  std::optional<Clock::time_point> shutdown_at;  // when the env server's SHUTDOWN came
};

// The RunAudit's view of one sample.
void audit_sample(record::RunAudit& audit, const wire::Sample& sample) {
  if (const auto* s = std::get_if<wire::WorldState>(&sample)) audit.state(*s);
  if (const auto* a = std::get_if<wire::ScoutAction>(&sample)) audit.action(*a);
  if (const auto* c = std::get_if<wire::EpisodeControl>(&sample)) audit.control(*c);
}

// --merge: the taps of a run's processes into one recording, every sample at the time
// its writer wrote it, in time order (each tap is; the merge keeps it so).
int merge(const cli::Args& args, const Config& config, EvalMode mode, const std::string& out) {
  node::init_log("gs-record");
  if (args.positionals().empty()) throw cli::UsageError("--merge: name the tap files to merge");
  Recording recording(out);
  record::RunAudit audit(config.world.scouts);
  const auto topics = record::run_topics(config.world.scouts, mode_locks(mode));
  std::map<std::string, uint16_t> channels;
  for (const auto& t : topics) channels[t.name] = recording.channel(t);
  std::vector<std::unique_ptr<record::TapReader>> taps;
  std::vector<record::TapRecord> heads;
  using Head = std::pair<uint64_t, size_t>;  // (time, tap)
  std::priority_queue<Head, std::vector<Head>, std::greater<Head>> order;
  for (const std::string& path : args.positionals()) {
    taps.push_back(std::make_unique<record::TapReader>(path));
    heads.emplace_back();
    if (taps.back()->next(heads.back())) order.push({heads.back().time_ns, taps.size() - 1});
  }
  uint64_t messages = 0;
  while (!order.empty()) {
    const size_t i = order.top().second;
    order.pop();
    const record::TapRecord& r = heads[i];
    const auto channel = channels.find(r.topic);
    if (channel == channels.end())
      throw std::runtime_error(args.positionals()[i] + ": topic " + r.topic + " is not one of the run's");
    std::visit([&](const auto& s) { recording.add(channel->second, record::to_json(s), r.time_ns); }, r.sample);
    audit_sample(audit, r.sample);
    ++messages;
    if (taps[i]->next(heads[i])) order.push({heads[i].time_ns, i});
  }
  recording.finish();
  for (size_t i = 0; i < taps.size(); ++i)
    if (taps[i]->truncated()) node::log("%s ends in a torn record (its process was killed): dropped", args.positionals()[i].c_str());
  const std::string gaps = audit.gaps();
  node::log("merged %zu taps into %s: %llu messages on %zu channels; %s", taps.size(), out.c_str(),
            static_cast<unsigned long long>(messages), topics.size(),
            (gaps.empty() ? "every state and action of the " + std::to_string(audit.episodes_ended()) + " episodes that ended"
                          : "warning: the recording misses samples: " + gaps).c_str());
  return 0;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"out", "config", "mode", "ready-file", "later", "settle-ms", "linger-ms", "repair-ms", "progress-s", "domain", "dds"}, {"discard", "merge"});
  const bool discard = args.flag("discard");
  const std::string out = discard ? args.value_or("out", "") : args.required("out");
  const Config config = load_config(args.required("config"));
  EvalMode mode = EvalMode::Crc;
  if (!parse_mode(args.value_or("mode", "crc"), mode)) throw cli::UsageError("--mode: '" + args.value_or("mode", "") + "' is not a mode");
  if (args.flag("merge")) return merge(args, config, mode, out);
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  const auto linger = std::chrono::milliseconds(args.integer("linger-ms", 300, 0, 600000));
  const auto settle = std::chrono::milliseconds(args.integer("settle-ms", 500, 0, 600000));
  const auto repair = std::chrono::milliseconds(args.integer("repair-ms", 4000, 0, 600000));
  const auto progress_every = std::chrono::seconds(args.integer("progress-s", 10, 1, 86400));
  const int domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  std::set<record::Party> later;
  try {
    later = record::parse_parties(args.value_or("later", "scouts"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--later: ") + e.what());
  }
  std::string vendor;
  try {
    vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  node::init_log("gs-record");
  Stop stop;
  node::handle_termination([&] {
    std::lock_guard<std::mutex> lock(stop.mutex);
    stop.signalled = true;
    stop.cv.notify_all();
  });

  std::optional<Recording> recording;
  if (!discard) recording.emplace(out);
  record::RunAudit audit(config.world.scouts);
  const auto topics = record::run_topics(config.world.scouts, mode_locks(mode));
  auto dds = transport::open_participant(vendor, domain);
  node::log("vendor %s, domain %d, %zu topics, %d scouts, into %s", dds->vendor(), domain, topics.size(),
            config.world.scouts, discard ? "nothing (--discard)" : out.c_str());
  std::atomic<uint64_t> received{0};
  std::vector<std::unique_ptr<transport::Subscription>> subs;
  for (const auto& t : topics) {
    const uint16_t channel = recording ? recording->channel(t) : 0;
    subs.push_back(record::with_wire_type(t.type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      return dds->subscribe<T>(t.name, t.qos, [&recording, &stop, &audit, &received, channel](const T& sample) {
        ++received;
        if (recording) recording->add(channel, record::to_json(sample));  // encoded here: DDS threads encode in parallel
        if constexpr (std::is_same_v<T, wire::WorldState>) audit.state(sample);
        if constexpr (std::is_same_v<T, wire::ScoutAction>) audit.action(sample);
        if constexpr (std::is_same_v<T, wire::EpisodeControl>) {
          audit.control(sample);
          if (sample.kind == static_cast<uint8_t>(wire::ControlKind::Shutdown) && sample.sender == node::kRoleEnvServer) {
            std::lock_guard<std::mutex> lock(stop.mutex);
            if (!stop.shutdown_at) stop.shutdown_at = Clock::now();
            stop.cv.notify_all();
          }
        }
      });
    }));
  }

  // Whether every writer the run puts on each topic is matched (but the later party's, or all).
  auto matched_all = [&](const std::set<record::Party>& left_out) {
    for (size_t i = 0; i < topics.size(); ++i)
      if (subs[i]->matched() < topics[i].writers_but(left_out)) return false;
    return true;
  };
  const auto ready_file = args.value("ready-file");
  bool ready = false, all = false;
  std::optional<Clock::time_point> matched_at;
  auto last_progress = Clock::now();
  std::unique_lock<std::mutex> lock(stop.mutex);
  // After SHUTDOWN: --linger-ms, then up to --repair-ms more until every ended episode is whole.
  auto over = [&] {
    if (!stop.shutdown_at) return false;
    const auto now = Clock::now();
    return now >= *stop.shutdown_at + linger + repair || (now >= *stop.shutdown_at + linger && audit.gaps().empty());
  };
  while (!stop.signalled && !over()) {
    stop.cv.wait_for(lock, std::chrono::milliseconds(10));
    if (!matched_at && matched_all(later)) matched_at = Clock::now();
    if (!ready && matched_at && Clock::now() >= *matched_at + settle) {
      ready = true;
      node::log("matched every writer but those of %s", record::party_names(later).c_str());
      if (ready_file) write_file_atomic(*ready_file, "matched\n");
    }
    if (ready && !all && matched_all({})) {
      all = true;
      node::log("matched those of %s too: every writer of the run", record::party_names(later).c_str());
    }
    if (Clock::now() - last_progress >= progress_every) {
      last_progress = Clock::now();
      node::log("%llu messages so far", static_cast<unsigned long long>(received.load()));
    }
  }
  lock.unlock();
  subs.clear();  // no callback runs past this point
  if (recording) recording->finish();
  const std::string gaps = audit.gaps();
  const std::string what = discard ? std::string("received (--discard: nothing written)") : "wrote " + out;
  node::log("%s: %llu messages on %zu channels; %s", what.c_str(),
            static_cast<unsigned long long>(received.load()), topics.size(),
            (gaps.empty() ? "every state and action of the " + std::to_string(audit.episodes_ended()) + " episodes that ended"
                          : "warning: the recording misses samples: " + gaps).c_str());
  return 0;
}

}  // namespace
}  // namespace gs

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-record", gs::kUsage}, argc, argv, gs::run); }
