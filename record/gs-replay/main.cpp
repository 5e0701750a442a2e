// gs-replay: publishes an MCAP recording (gs-record's) back on a DDS domain, at its
// own pace or as fast as possible: the same frames into a new build's processes.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>
#include <variant>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "gs/record/mcap.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"
#include "gs/transport/topics.h"
#include "process.h"

namespace gs {
namespace {

const char* const kUsage =
    "usage: gs-replay FILE.mcap [options]\n"
    "  Publishes a recording's messages (gs-record's: JSON with gs.wire.* schemas) on their\n"
    "  topics, with the QoS the channel records, in log-time order: at the recorded pace, or\n"
    "  --fast. Waits first until every topic it writes has a matched reader (or --readers,\n"
    "  or --wait-ms).\n"
    "  Replaying gs/link/rx/<i> and gs/episode/control into fresh gs-scout processes of the\n"
    "  same config and mode gives the recorded gs/scout/action samples.\n"
    "  Open loop, a scout that falls behind by more than its reader's queue loses frames;\n"
    "  --lockstep paces the replay by the live scouts instead: at each recorded action it\n"
    "  waits for that scout's action of the same episode and step (whatever its value).\n"
    "  Topics: writes the recording's topics (or --topics); reads gs/scout/action with\n"
    "  --lockstep, else nothing.\n"
    "  Exit status: 0 replayed; 1 an error; 2 bad input (a truncated or corrupt file, an\n"
    "  unknown topic, a message its schema does not describe).\n"
    "  --topics T,T...   only these topics (default every topic in the file)\n"
    "  --fast            as fast as possible, not at the recorded pace\n"
    "  --lockstep        wait at each recorded gs/scout/action for the live one (needs\n"
    "                    --topics, without gs/scout/action)\n"
    "  --gate-ms MS      how long to wait for each live action before going on (default 5000)\n"
    "  --readers T=N,... wait for N matched readers on topic T, not 1 (a topic gs-record reads\n"
    "                    too has one more than the processes replayed into)\n"
    "  --wait-ms MS      how long to wait for readers before publishing anyway (default 10000)\n"
    "  --linger-ms MS    how long to stay after the last message, for delivery (default 500)\n"
    "  --progress-s S    a progress line every S seconds (default 10)\n"
    "  --domain D        the DDS domain (default 0)\n"
    "  --dds V           fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --help, --version\n";

using Clock = std::chrono::steady_clock;

// A recording that cannot be replayed (truncated, corrupt, not gs-record's): exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};
using wire::Sample;

struct Topic {
  std::string name;
  transport::WireType type;
  transport::TopicQos qos;
};

// An item of the replay: a message to publish on topics[topic], or, under --lockstep,
// a recorded scout action to wait for (topic == kGate).
constexpr size_t kGate = SIZE_MAX;
struct Item {
  uint64_t log_time;
  size_t topic;
  Sample sample;
};

struct Recording {
  std::vector<Topic> topics;
  std::vector<Item> items;  // in log-time order
};

transport::WireType type_of_schema(const std::string& name, const std::string& topic) {
  for (size_t t = 0; t < transport::kWireTypeCount; ++t)
    if (record::schema_name(static_cast<transport::WireType>(t)) == name) return static_cast<transport::WireType>(t);
  throw BadInput("channel " + topic + ": schema '" + name + "' is not a guidescout wire type (gs.wire.*)");
}

transport::TopicQos qos_of(const record::Channel& c) {
  transport::TopicQos q = topics::data_qos();
  auto flag = [&](const char* key, bool fallback) {
    const auto it = c.metadata.find(key);
    return it == c.metadata.end() ? fallback : it->second == "true";
  };
  q.reliable = flag("reliable", q.reliable);
  q.transient_local = flag("transient_local", q.transient_local);
  if (const auto it = c.metadata.find("depth"); it != c.metadata.end())
    q.depth = static_cast<int>(cli::parse_integer(it->second, "channel " + c.topic + " metadata depth", 1, 100000));
  return q;
}

std::set<std::string> wanted_topics(const cli::Args& args) {
  std::set<std::string> out;
  const std::string list = args.value_or("topics", "");
  for (size_t at = 0; at < list.size();) {
    const size_t comma = std::min(list.find(',', at), list.size());
    if (comma > at) out.insert(list.substr(at, comma - at));
    at = comma + 1;
  }
  return out;
}

void check_wanted_in_file(const std::string& path, const std::set<std::string>& wanted, const std::set<std::string>& in_file) {
  for (const auto& name : wanted)
    if (!in_file.count(name)) {
      std::string known;
      for (const auto& k : in_file) known += (known.empty() ? "" : ", ") + k;
      throw cli::UsageError("--topics: " + name + " is not in " + path + " (it has " + known + ")");
    }
}

// The whole file, checked and decoded before anything is published: bad input is
// an exit 2 with nothing sent. With `gates`, the recorded scout actions come too.
Recording load(const std::string& path, const std::set<std::string>& wanted, bool gates) {
  std::map<uint16_t, record::Schema> schemas;
  std::map<uint16_t, size_t> channel_topic;  // channel id -> index into topics, or kGate
  std::set<std::string> in_file;
  Recording r;
  record::McapVisitor v;
  v.on_schema = [&](const record::Schema& s) { schemas[s.id] = s; };
  v.on_channel = [&](const record::Channel& c) {
    in_file.insert(c.topic);
    const bool gate = gates && c.topic == topics::kScoutAction;
    if (!gate && !wanted.empty() && !wanted.count(c.topic)) return;
    const auto s = schemas.find(c.schema_id);
    if (s == schemas.end()) throw BadInput(path + ": channel " + c.topic + " has no schema");
    if (c.message_encoding != "json") throw BadInput(path + ": channel " + c.topic + ": encoding '" + c.message_encoding + "', not json");
    const transport::WireType type = type_of_schema(s->second.name, c.topic);
    channel_topic[c.id] = gate ? kGate : r.topics.size();
    if (!gate) r.topics.push_back({c.topic, type, qos_of(c)});
  };
  v.on_message = [&](const record::Message& m) {
    const auto it = channel_topic.find(m.channel_id);
    if (it == channel_topic.end()) return;
    const bool gate = it->second == kGate;
    const std::string& name = gate ? topics::kScoutAction : r.topics[it->second].name;
    try {
      r.items.push_back({m.log_time, it->second,
                         record::with_wire_type(gate ? transport::WireType::ScoutAction : r.topics[it->second].type, [&](auto* type) {
                           return Sample(record::from_json<std::remove_pointer_t<decltype(type)>>(m.data));
                         })});
    } catch (const std::invalid_argument& e) {
      throw BadInput(path + ": " + name + " message " + std::to_string(m.sequence) + ": " + e.what());
    }
  };
  try {
    record::read_mcap_file(path, v);
  } catch (const record::McapError& e) {
    throw BadInput(e.what());
  }
  check_wanted_in_file(path, wanted, in_file);
  if (gates && !in_file.count(topics::kScoutAction))
    throw cli::UsageError("--lockstep: " + path + " has no " + topics::kScoutAction + " channel to pace by");
  std::stable_sort(r.items.begin(), r.items.end(), [](const Item& a, const Item& b) { return a.log_time < b.log_time; });
  return r;
}

// --readers: how many matched readers to wait for on each named topic.
std::map<std::string, int> wanted_readers(const cli::Args& args) {
  std::map<std::string, int> out;
  const std::string list = args.value_or("readers", "");
  for (size_t at = 0; at < list.size();) {
    const size_t comma = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, comma - at);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw cli::UsageError("--readers: '" + item + "' is not TOPIC=N");
    out[item.substr(0, eq)] = static_cast<int>(cli::parse_integer(item.substr(eq + 1), "--readers " + item.substr(0, eq), 1, 1000));
    at = comma + 1;
  }
  return out;
}

// --lockstep: the live scouts' actions, so the replay waits at each recorded action
// for the live one of that scout, episode and step. Open loop, a scout that falls
// behind by more than its reader's keep-last depth loses frames; paced by the scouts,
// none is in flight for long.
class LiveActions {
 public:
  explicit LiveActions(transport::Participant& dds)
      : sub_(dds.subscribe<wire::ScoutAction>(topics::kScoutAction, topics::data_qos(), [this](const wire::ScoutAction& a) {
          const std::lock_guard<std::mutex> lock(mutex_);
          seen_.insert(key(a));
          arrived_.notify_all();
        })) {}
  int matched() const { return sub_->matched(); }
  // False if it has not come by `until` (or the replay was stopped).
  bool wait_for(const wire::ScoutAction& a, Clock::time_point until, const std::atomic<bool>& stopped) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!seen_.count(key(a))) {
      if (stopped || Clock::now() >= until) return false;
      arrived_.wait_until(lock, std::min(until, Clock::now() + std::chrono::milliseconds(100)));
    }
    seen_.erase(seen_.find(key(a)));  // one of them: a scout may act twice on a step (docs/RELIABILITY.md)
    return true;
  }

 private:
  using Key = std::tuple<uint32_t, uint32_t, uint16_t>;
  static Key key(const wire::ScoutAction& a) { return {a.episode, a.step, a.scout}; }
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::multiset<Key> seen_;
  std::unique_ptr<transport::Subscription> sub_;  // last: its callback uses the members above
};

struct Options {
  std::string path;
  bool fast = false;
  bool lockstep = false;
  std::chrono::milliseconds wait{}, gate{}, linger{};
  std::chrono::seconds progress_every{};
  int domain = 0;
  std::string vendor;
  std::map<std::string, int> readers;
  std::set<std::string> topics;
};

Options parse(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"topics", "readers", "wait-ms", "gate-ms", "linger-ms", "progress-s", "domain", "dds"},
                       {"fast", "lockstep"});
  if (args.positionals().size() != 1) throw cli::UsageError("give one recording (FILE.mcap)");
  Options o;
  o.path = args.positionals()[0];
  o.fast = args.flag("fast");
  o.lockstep = args.flag("lockstep");
  o.wait = std::chrono::milliseconds(args.integer("wait-ms", 10000, 0, 600000));
  o.gate = std::chrono::milliseconds(args.integer("gate-ms", 5000, 1, 600000));
  o.linger = std::chrono::milliseconds(args.integer("linger-ms", 500, 0, 600000));
  o.progress_every = std::chrono::seconds(args.integer("progress-s", 10, 1, 86400));
  o.domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  try {
    o.vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  o.readers = wanted_readers(args);
  o.topics = wanted_topics(args);
  if (o.lockstep && (o.topics.empty() || o.topics.count(topics::kScoutAction)))
    throw cli::UsageError("--lockstep waits for the live " + topics::kScoutAction + ": give --topics without it");
  return o;
}

// One writer per topic, each behind the same signature: publish a Sample, count readers.
struct Writers {
  std::vector<std::function<void(const Sample&)>> publish;
  std::vector<std::function<int()>> matched;
};

Writers open_writers(transport::Participant& dds, const std::vector<Topic>& topics) {
  Writers out;
  for (const auto& t : topics)
    record::with_wire_type(t.type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      auto w = std::make_shared<transport::Writer<T>>(dds.writer<T>(t.name, t.qos));
      out.publish.push_back([w](const Sample& s) { w->write(std::get<T>(s)); });
      out.matched.push_back([w] { return w->matched(); });
      return 0;
    });
  return out;
}

// Waits until `count()` reaches `want` or the deadline; warns if it did not.
void wait_for_match(const std::function<int()>& count, int want, const std::string& what, Clock::time_point until,
                    const std::atomic<bool>& stopped) {
  while (count() < want && Clock::now() < until && !stopped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (count() < want) node::log("warning: %d of %d %s: publishing anyway", count(), want, what.c_str());
}

int scouts_acting(const std::vector<Item>& items) {
  std::set<uint16_t> scouts;
  for (const Item& item : items)
    if (item.topic == kGate) scouts.insert(std::get<wire::ScoutAction>(item.sample).scout);
  return static_cast<int>(scouts.size());
}

void wait_for_readers(const Options& o, const Recording& r, const Writers& w, LiveActions* live, const std::atomic<bool>& stopped) {
  const auto until = Clock::now() + o.wait;
  for (size_t i = 0; i < r.topics.size(); ++i) {
    const auto it = o.readers.find(r.topics[i].name);
    wait_for_match(w.matched[i], it == o.readers.end() ? 1 : it->second, "readers on " + r.topics[i].name, until, stopped);
  }
  if (live) wait_for_match([live] { return live->matched(); }, scouts_acting(r.items), "scouts' writers on " + topics::kScoutAction, until, stopped);
}

// Publishes every item in order; under --lockstep waits at each gate. Returns how many were sent.
size_t publish_all(const Options& o, const Recording& r, const Writers& w, LiveActions* live, const std::atomic<bool>& stopped) {
  const auto start = Clock::now();
  auto last_progress = start;
  size_t sent = 0, late = 0;
  for (const Item& item : r.items) {
    if (stopped) break;
    if (!o.fast) std::this_thread::sleep_until(start + std::chrono::nanoseconds(item.log_time - r.items.front().log_time));
    if (item.topic == kGate) {
      const auto& a = std::get<wire::ScoutAction>(item.sample);
      if (!live->wait_for(a, Clock::now() + o.gate, stopped) && !stopped && late++ == 0)
        node::log("warning: scout %u did not act on episode %u step %u within %lld ms: going on", a.scout, a.episode, a.step,
                  static_cast<long long>(o.gate.count()));
      continue;
    }
    w.publish[item.topic](item.sample);
    ++sent;
    if (Clock::now() - last_progress >= o.progress_every) {
      last_progress = Clock::now();
      node::log("%zu of %zu messages", sent, r.items.size());
    }
  }
  if (late > 1) node::log("warning: %zu recorded actions had no live one within %lld ms", late, static_cast<long long>(o.gate.count()));
  return sent;
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Recording r;
  try {
    r = load(o.path, o.topics, o.lockstep);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "gs-replay: %s\n", e.what());
    return 2;
  }
  for (const auto& [name, n] : o.readers)
    if (std::none_of(r.topics.begin(), r.topics.end(), [&](const Topic& t) { return t.name == name; }))
      throw cli::UsageError("--readers: " + name + " is not a topic this replay writes");
  node::init_log("gs-replay");
  std::atomic<bool> stopped{false};
  node::handle_termination([&] { stopped = true; });
  auto dds = transport::open_participant(o.vendor, o.domain);
  const size_t messages = r.items.size() - (o.lockstep ? std::count_if(r.items.begin(), r.items.end(), [](const Item& i) { return i.topic == kGate; }) : 0);
  node::log("vendor %s, domain %d: %zu messages on %zu topics from %s, %s%s", dds->vendor(), o.domain, messages,
            r.topics.size(), o.path.c_str(), o.fast ? "as fast as possible" : "at the recorded pace",
            o.lockstep ? ", in step with the live scouts" : "");
  const Writers w = open_writers(*dds, r.topics);
  std::unique_ptr<LiveActions> live = o.lockstep ? std::make_unique<LiveActions>(*dds) : nullptr;
  wait_for_readers(o, r, w, live.get(), stopped);
  const size_t sent = publish_all(o, r, w, live.get(), stopped);
  std::this_thread::sleep_for(o.linger);  // reliable writers deliver before the participant goes
  node::log("replayed %zu of %zu messages", sent, messages);
  return stopped ? 130 : 0;
}

}  // namespace
}  // namespace gs

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-replay", gs::kUsage}, argc, argv, gs::run); }
