// gs-replay: publishes an MCAP recording (gs-record's) back on a DDS domain, at its
// own pace or as fast as possible: the same frames into a new build's processes.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <thread>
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
    "  Topics: writes the recording's topics (or --topics); reads nothing.\n"
    "  Exit status: 0 replayed; 1 an error; 2 bad input (a truncated or corrupt file, an\n"
    "  unknown topic, a message its schema does not describe).\n"
    "  --topics T,T...   only these topics (default every topic in the file)\n"
    "  --fast            as fast as possible, not at the recorded pace\n"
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

struct Item {
  uint64_t log_time;
  size_t topic;  // index into the topics
  Sample sample;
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

// The whole file, checked and decoded before anything is published: bad input is
// an exit 2 with nothing sent.
std::vector<Item> load(const std::string& path, const std::set<std::string>& wanted, std::vector<Topic>& topics) {
  std::map<uint16_t, record::Schema> schemas;
  std::map<uint16_t, size_t> channel_topic;  // channel id -> index into topics
  std::set<std::string> in_file;
  std::vector<Item> items;
  record::McapVisitor v;
  v.on_schema = [&](const record::Schema& s) { schemas[s.id] = s; };
  v.on_channel = [&](const record::Channel& c) {
    in_file.insert(c.topic);
    if (!wanted.empty() && !wanted.count(c.topic)) return;
    const auto s = schemas.find(c.schema_id);
    if (s == schemas.end()) throw BadInput(path + ": channel " + c.topic + " has no schema");
    if (c.message_encoding != "json") throw BadInput(path + ": channel " + c.topic + ": encoding '" + c.message_encoding + "', not json");
    channel_topic[c.id] = topics.size();
    topics.push_back({c.topic, type_of_schema(s->second.name, c.topic), qos_of(c)});
  };
  v.on_message = [&](const record::Message& m) {
    const auto it = channel_topic.find(m.channel_id);
    if (it == channel_topic.end()) return;
    const Topic& t = topics[it->second];
    try {
      items.push_back({m.log_time, it->second, record::with_wire_type(t.type, [&](auto* type) {
                         return Sample(record::from_json<std::remove_pointer_t<decltype(type)>>(m.data));
                       })});
    } catch (const std::invalid_argument& e) {
      throw BadInput(path + ": " + t.name + " message " + std::to_string(m.sequence) + ": " + e.what());
    }
  };
  try {
    record::read_mcap_file(path, v);
  } catch (const record::McapError& e) {
    throw BadInput(e.what());
  }
  for (const auto& name : wanted)
    if (!in_file.count(name)) {
      std::string known;
      for (const auto& k : in_file) known += (known.empty() ? "" : ", ") + k;
      throw cli::UsageError("--topics: " + name + " is not in " + path + " (it has " + known + ")");
    }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.log_time < b.log_time; });
  return items;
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

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"topics", "readers", "wait-ms", "linger-ms", "progress-s", "domain", "dds"}, {"fast"});
  if (args.positionals().size() != 1) throw cli::UsageError("give one recording (FILE.mcap)");
  const std::string path = args.positionals()[0];
  const bool fast = args.flag("fast");
  const auto wait = std::chrono::milliseconds(args.integer("wait-ms", 10000, 0, 600000));
  const auto linger = std::chrono::milliseconds(args.integer("linger-ms", 500, 0, 600000));
  const auto progress_every = std::chrono::seconds(args.integer("progress-s", 10, 1, 86400));
  const int domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  std::string vendor;
  try {
    vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  const auto readers = wanted_readers(args);
  std::vector<Topic> topics;
  std::vector<Item> items;
  try {
    items = load(path, wanted_topics(args), topics);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "gs-replay: %s\n", e.what());
    return 2;
  }
  for (const auto& [name, n] : readers)
    if (std::none_of(topics.begin(), topics.end(), [&](const Topic& t) { return t.name == name; }))
      throw cli::UsageError("--readers: " + name + " is not a topic this replay writes");
  node::init_log("gs-replay");
  std::atomic<bool> stopped{false};
  node::handle_termination([&] { stopped = true; });
  auto dds = transport::open_participant(vendor, domain);
  node::log("vendor %s, domain %d: %zu messages on %zu topics from %s, %s", dds->vendor(), domain, items.size(),
            topics.size(), path.c_str(), fast ? "as fast as possible" : "at the recorded pace");

  // One writer per topic, each behind the same signature: publish a Sample, count readers.
  std::vector<std::function<void(const Sample&)>> publish;
  std::vector<std::function<int()>> matched;
  for (const auto& t : topics)
    record::with_wire_type(t.type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      auto w = std::make_shared<transport::Writer<T>>(dds->writer<T>(t.name, t.qos));
      publish.push_back([w](const Sample& s) { w->write(std::get<T>(s)); });
      matched.push_back([w] { return w->matched(); });
      return 0;
    });
  const auto wait_end = Clock::now() + wait;
  for (size_t i = 0; i < topics.size(); ++i) {
    const auto it = readers.find(topics[i].name);
    const int want = it == readers.end() ? 1 : it->second;
    while (matched[i]() < want && Clock::now() < wait_end && !stopped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (matched[i]() < want)
      node::log("warning: %d of %d readers on %s: publishing anyway", matched[i](), want, topics[i].name.c_str());
  }

  const auto start = Clock::now();
  auto last_progress = start;
  size_t sent = 0;
  for (const Item& item : items) {
    if (stopped) break;
    if (!fast) std::this_thread::sleep_until(start + std::chrono::nanoseconds(item.log_time - items.front().log_time));
    publish[item.topic](item.sample);
    ++sent;
    if (Clock::now() - last_progress >= progress_every) {
      last_progress = Clock::now();
      node::log("%zu of %zu messages", sent, items.size());
    }
  }
  std::this_thread::sleep_for(linger);  // reliable writers deliver before the participant goes
  node::log("replayed %zu of %zu messages", sent, items.size());
  return stopped ? 130 : 0;
}

}  // namespace
}  // namespace gs

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-replay", gs::kUsage}, argc, argv, gs::run); }
