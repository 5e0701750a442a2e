#pragma once
// The four nodes of a run as the processes build them, wired by topic (fake_context.h's
// Wiring: no DDS, zero latency), for tests that compare a whole run with gs-eval's or
// gs-train's in one process.
#include <functional>
#include <memory>
#include <vector>

#include "env_server_node.h"
#include "fake_context.h"
#include "guide_node.h"
#include "proxy_node.h"
#include "scout_node.h"

namespace gs::nodetest {

struct WiredNodes {
  // `channel` and `noise_seed` are the proxy's; each scout gets the env server's
  // world, mode and p, the config's link, and whatever `more` adds.
  WiredNodes(const Config& c, const node::EnvServerSettings& es, ChannelSpec channel, uint64_t noise_seed,
             const std::function<void(node::ScoutSettings&)>& more = {}) {
    env = std::make_unique<node::EnvServerNode>(es, store);
    guide = std::make_unique<node::GuideNode>(node::GuideSettings{es.world, c.link, es.mode, es.p});
    channel.p = es.p;
    proxy = std::make_unique<node::ProxyNode>(node::ProxySettings{es.world, c.link, channel, noise_seed, es.mode}, nullptr);
    wiring.add(*env);
    wiring.add(*guide);
    wiring.add(*proxy);
    for (int id = 1; id <= es.world.scouts; ++id) {
      node::ScoutSettings s;
      s.shape = es.world;
      s.link = c.link;
      s.mode = es.mode;
      s.p = es.p;
      s.id = id;
      if (more) more(s);
      scouts.push_back(std::make_unique<node::ScoutNode>(std::move(s)));
      wiring.add(*scouts.back());
    }
  }
  // Every episode, with no timer fired (the lockstep never waited), then SHUTDOWN,
  // which every node obeys, and each node stopped as its driver would.
  void run() {
    wiring.start();
    ASSERT_TRUE(wiring.run([&] { return wiring.cx(0).exit_code().has_value(); })) << "the run stalled";
    EXPECT_EQ(wiring.cx(0).exit_code(), 0);
    EXPECT_EQ(wiring.cx(0).now(), Time(0)) << "a timer fired: the lockstep waited";
    wiring.stop(0);
    wiring.run([] { return false; }, 100);
    for (size_t i = 1; i < 3 + scouts.size(); ++i) {
      EXPECT_EQ(wiring.cx(i).exit_code(), 0) << "node " << i << " did not obey SHUTDOWN";
      wiring.stop(i);
    }
  }
  MemoryEpisodeStore store;
  std::unique_ptr<node::EnvServerNode> env;
  std::unique_ptr<node::GuideNode> guide;
  std::unique_ptr<node::ProxyNode> proxy;
  std::vector<std::unique_ptr<node::ScoutNode>> scouts;
  Wiring wiring;
};

}  // namespace gs::nodetest
