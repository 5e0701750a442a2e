// --merge: the taps of a run's processes into one recording, every sample at the time
// its writer wrote it, in time order (each tap is; the merge keeps it so).
#include <functional>
#include <map>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include "gs/record/audit.h"
#include "gs/record/run_topics.h"
#include "gs/record/tap.h"
#include "gs/record/wire_json.h"
#include "process.h"
#include "recording.h"
#include "sources.h"

namespace gs::record_cli {

int merge_taps(const cli::Args& args, const Config& config, EvalMode mode, const std::string& out) {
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
    audit.sample(r.sample);
    ++messages;
    if (taps[i]->next(heads[i])) order.push({heads[i].time_ns, i});
  }
  recording.finish();
  for (size_t i = 0; i < taps.size(); ++i)
    if (taps[i]->truncated()) node::log("%s ends in a torn record (its process was killed): dropped", args.positionals()[i].c_str());
  node::log("merged %zu taps into %s: %llu messages on %zu channels; %s", taps.size(), out.c_str(),
            static_cast<unsigned long long>(messages), topics.size(), audit.verdict().c_str());
  return 0;
}

}  // namespace gs::record_cli
