// The live source: every topic of the running system, subscribed to over DDS, into
// the recording (or nowhere, --discard) until the env server's SHUTDOWN (then
// --linger-ms, and up to --repair-ms while an ended episode is short), or a signal.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <type_traits>
#include <vector>

#include "gs/base/atomic_file.h"
#include "gs/record/audit.h"
#include "gs/record/run_topics.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"
#include "gs/transport/participant.h"
#include "process.h"
#include "recording.h"
#include "roles.h"
#include "sources.h"

namespace gs::record_cli {

namespace {

using Clock = std::chrono::steady_clock;

struct LiveOptions {
  std::chrono::milliseconds linger{0}, settle{0}, repair{0};
  std::chrono::seconds progress_every{0};
  int domain = 0;
  std::set<record::Party> later;
  std::string vendor;
  std::optional<std::string> ready_file;
};

LiveOptions live_options(const cli::Args& args) {
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  LiveOptions o;
  o.linger = std::chrono::milliseconds(args.integer("linger-ms", 300, 0, 600000));
  o.settle = std::chrono::milliseconds(args.integer("settle-ms", 500, 0, 600000));
  o.repair = std::chrono::milliseconds(args.integer("repair-ms", 4000, 0, 600000));
  o.progress_every = std::chrono::seconds(args.integer("progress-s", 10, 1, 86400));
  o.domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  o.ready_file = args.value("ready-file");
  try {
    o.later = record::parse_parties(args.value_or("later", "scouts"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--later: ") + e.what());
  }
  try {
    o.vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  return o;
}

// What the DDS threads share with the main thread.
struct Live {
  explicit Live(int scouts) : audit(scouts) {}
  std::optional<Recording> recording;
  record::RunAudit audit;
  std::atomic<uint64_t> received{0};
  std::mutex mutex;
  std::condition_variable cv;
  bool signalled = false;
  std::optional<Clock::time_point> shutdown_at;  // when the env server's SHUTDOWN came
};

// One sample, on the DDS thread that delivers it (so the threads encode in parallel).
template <class T>
void take(Live& live, uint16_t channel, const T& sample) {
  ++live.received;
  if (live.recording) live.recording->add(channel, record::to_json(sample));
  if constexpr (std::is_same_v<T, wire::WorldState>) live.audit.state(sample);
  if constexpr (std::is_same_v<T, wire::ScoutAction>) live.audit.action(sample);
  if constexpr (std::is_same_v<T, wire::EpisodeControl>) {
    live.audit.control(sample);
    if (sample.kind == static_cast<uint8_t>(wire::ControlKind::Shutdown) && sample.sender == node::kRoleEnvServer) {
      std::lock_guard<std::mutex> lock(live.mutex);
      if (!live.shutdown_at) live.shutdown_at = Clock::now();
      live.cv.notify_all();
    }
  }
}

using Subscriptions = std::vector<std::unique_ptr<transport::Subscription>>;

Subscriptions subscribe_all(transport::Participant& dds, const std::vector<record::RunTopic>& topics, Live& live) {
  Subscriptions subs;
  for (const auto& t : topics) {
    const uint16_t channel = live.recording ? live.recording->channel(t) : 0;
    subs.push_back(record::with_wire_type(t.type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      return dds.subscribe<T>(t.name, t.qos, [&live, channel](const T& sample) { take(live, channel, sample); });
    }));
  }
  return subs;
}

// The main thread's wait, looking every 10 ms: says when every writer of the run but
// the later party's is matched (and, --settle-ms on, writes --ready-file), then the
// rest; a progress line every --progress-s.
class Wait {
 public:
  Wait(const LiveOptions& o, const std::vector<record::RunTopic>& topics, const Subscriptions& subs, Live& live)
      : o_(o), topics_(topics), subs_(subs), live_(live) {}

  void until_over() {
    std::unique_lock<std::mutex> lock(live_.mutex);
    while (!live_.signalled && !over()) {
      live_.cv.wait_for(lock, std::chrono::milliseconds(10));
      look();
    }
  }

 private:
  // Whether every writer the run puts on each topic is matched (but left_out's).
  bool matched_all(const std::set<record::Party>& left_out) const {
    for (size_t i = 0; i < topics_.size(); ++i)
      if (subs_[i]->matched() < topics_[i].writers_but(left_out)) return false;
    return true;
  }

  // After SHUTDOWN: --linger-ms, then up to --repair-ms more until every ended episode is whole.
  bool over() const {
    if (!live_.shutdown_at) return false;
    const auto now = Clock::now();
    const auto lingered = *live_.shutdown_at + o_.linger;
    return now >= lingered + o_.repair || (now >= lingered && live_.audit.gaps().empty());
  }

  void look() {
    if (!matched_at_ && matched_all(o_.later)) matched_at_ = Clock::now();
    if (!ready_ && matched_at_ && Clock::now() >= *matched_at_ + o_.settle) {
      ready_ = true;
      node::log("matched every writer but those of %s", record::party_names(o_.later).c_str());
      if (o_.ready_file) write_file_atomic(*o_.ready_file, "matched\n");
    }
    if (ready_ && !all_ && matched_all({})) {
      all_ = true;
      node::log("matched those of %s too: every writer of the run", record::party_names(o_.later).c_str());
    }
    if (Clock::now() - last_progress_ >= o_.progress_every) {
      last_progress_ = Clock::now();
      node::log("%llu messages so far", static_cast<unsigned long long>(live_.received.load()));
    }
  }

  const LiveOptions& o_;
  const std::vector<record::RunTopic>& topics_;
  const Subscriptions& subs_;
  Live& live_;
  bool ready_ = false, all_ = false;
  std::optional<Clock::time_point> matched_at_;
  Clock::time_point last_progress_ = Clock::now();
};

}  // namespace

int record_live(const cli::Args& args, const Config& config, EvalMode mode, const std::string& out, bool discard) {
  const LiveOptions o = live_options(args);
  node::init_log("gs-record");
  Live live(config.world.scouts);
  node::handle_termination([&] {
    std::lock_guard<std::mutex> lock(live.mutex);
    live.signalled = true;
    live.cv.notify_all();
  });
  if (!discard) live.recording.emplace(out);
  const auto topics = record::run_topics(config.world.scouts, mode_locks(mode));
  auto dds = transport::open_participant(o.vendor, o.domain);
  node::log("vendor %s, domain %d, %zu topics, %d scouts, into %s", dds->vendor(), o.domain, topics.size(),
            config.world.scouts, discard ? "nothing (--discard)" : out.c_str());
  Subscriptions subs = subscribe_all(*dds, topics, live);
  Wait(o, topics, subs, live).until_over();
  subs.clear();  // no callback runs past this point
  if (live.recording) live.recording->finish();
  const std::string what = discard ? std::string("received (--discard: nothing written)") : "wrote " + out;
  node::log("%s: %llu messages on %zu channels; %s", what.c_str(),
            static_cast<unsigned long long>(live.received.load()), topics.size(), live.audit.verdict().c_str());
  return 0;
}

}  // namespace gs::record_cli
