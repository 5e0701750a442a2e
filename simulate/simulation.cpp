#include "simulation.h"
#include "simulation_parts.h"

#include <algorithm>
#include <cstdarg>
#include <deque>
#include <map>

#include "env_server_node.h"
#include "guide_node.h"
#include "proxy_node.h"
#include "scout_node.h"

namespace gs::simulate {

namespace {

// The proxy's kept channel command, in memory: it outlives a crashed proxy.
class MemoryChannel : public node::ChannelMemory {
 public:
  std::optional<wire::ChannelControl> read() override { return kept_; }
  void keep(const wire::ChannelControl& c) override { kept_ = c; }

 private:
  std::optional<wire::ChannelControl> kept_;
};

// The guide's kept V, in memory: it outlives a crashed guide.
class MemoryCopies : public node::CopiesMemory {
 public:
  std::optional<int> read() override { return kept_; }
  void keep(int copies) override { kept_ = copies; }

 private:
  std::optional<int> kept_;
};

}  // namespace

bool Simulation::Later::operator()(const Event* a, const Event* b) const {
  return a->at != b->at ? a->at > b->at : a->seq > b->seq;
}

void Simulation::MemberContext::stop_reading(int in_port) {
  sim_.members_[static_cast<size_t>(member_)]->reading.at(static_cast<size_t>(in_port)) = false;
}

void SimulatedJournal::forget_last() { lose_last(); }

Simulation::Simulation(const RunSpec& run, const std::vector<ReferenceEpisode>& reference, uint64_t seed,
                       Fault fault, std::FILE* trace)
    : run_(run), reference_(reference), seed_(seed), fault_(fault), trace_(trace), rng_(hash_combine(0x73696D, seed)),
      invariants_(run, reference) {
  build_members();
  plan_fault();
}

Simulation::~Simulation() {
  while (!queue_.empty()) {
    delete queue_.top();
    queue_.pop();
  }
}

std::string Simulation::name(int member) const { return members_[static_cast<size_t>(member)]->name; }

void Simulation::trace(const char* format, ...) {
  if (!trace_) return;
  va_list args;
  va_start(args, format);
  std::vfprintf(trace_, format, args);
  va_end(args);
}

// Members: 0 the env server, 1 the guide, 2 the proxy, 3.. the scouts (as launch/run starts them).
void Simulation::build_members() {
  std::vector<std::string> names = {"env_server", "guide", "proxy"};
  for (int id = 1; id <= run_.config.world.scouts; ++id) names.push_back("scout" + std::to_string(id));
  for (size_t i = 0; i < names.size(); ++i) {
    auto m = std::make_unique<Member>();
    m->name = names[i];
    m->cx = std::make_unique<MemberContext>(*this, static_cast<int>(i));
    members_.push_back(std::move(m));
  }
  channel_memory_ = std::make_unique<MemoryChannel>();
  copies_memory_ = std::make_unique<MemoryCopies>();
  for (size_t i = 0; i < members_.size(); ++i) {
    members_[i]->node = make_node(static_cast<int>(i));
    members_[i]->reading.assign(members_[i]->node->ports().in.size(), true);
    members_[i]->history.resize(members_[i]->node->ports().out.size());
    for (size_t p = 0; p < members_[i]->node->ports().out.size(); ++p) members_[i]->writers.push_back(next_writer_++);
    // The processes come up in any order, within 30 ms.
    auto e = std::make_unique<Event>();
    e->kind = Event::Start;
    e->member = static_cast<int>(i);
    e->at = Time(static_cast<int64_t>(rng_.uniform(30000)) * 1000);
    push(std::move(e));
  }
}

// The node as its process builds it from the same options (launch/run's defaults).
std::unique_ptr<node::Node> Simulation::make_node(int member) {
  const Config& c = run_.config;
  if (member == 0) {
    node::EnvServerSettings s;
    s.world = c.world;
    s.config_source = c.source;
    s.mode = run_.mode;
    s.p = run_.p;
    s.seed = run_.eval_seed;
    s.episodes = run_.episodes;
    s.max_steps = run_.max_steps;
    s.abort_on_missing = run_.abort_on_missing;
    return std::make_unique<node::EnvServerNode>(s, store_);
  }
  if (member == 1)
    return std::make_unique<node::GuideNode>(node::GuideSettings{c.world, c.link, run_.mode, run_.p},
                                             copies_memory_.get());
  if (member == 2) {
    node::ProxySettings s{c.world, c.link, c.channel, c.seeds.noise, run_.mode};
    s.channel.p = run_.p;
    return std::make_unique<node::ProxyNode>(s, channel_memory_.get());
  }
  node::ScoutSettings s;
  s.shape = c.world;
  s.link = c.link;
  s.mode = run_.mode;
  s.p = run_.p;
  s.id = member - 2;
  s.nets = run_.nets;
  return std::make_unique<node::ScoutNode>(std::move(s));
}

}  // namespace gs::simulate
