// node/dds_driver.cpp on real participants (Cyclone DDS, loopback, domain 61): its
// main thread sleeps until the node's next timer, so a timer that a handler sets
// sooner than that must wake it, or it fires late.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>

#include "gs/transport/participant.h"
#include "gs/transport/topics.h"
#include "process.h"

namespace {

using namespace gs;
using namespace std::chrono_literals;
using node::Time;

constexpr const char* kTopic = "gs/test/driver";

// No timer until a sample comes; then one 50 ms on, which ends the run (status 7).
class TimerAfterASample : public node::Node {
 public:
  TimerAfterASample() { ports_.in = {{kTopic, transport::WireType::ScoutAction, topics::data_qos(), 1, "the test"}}; }
  const node::Ports& ports() const override { return ports_; }
  void start(node::Context&) override {}
  void on_sample(int, node::SampleView, const transport::SampleOrigin&, node::Context& cx) override {
    sample_at = cx.now();
    due_ = sample_at + 50ms;
  }
  std::optional<Time> next_timer() const override { return due_; }
  void on_timer(node::Context& cx) override {
    fired_at = cx.now();
    due_.reset();
    cx.finish(7);
  }
  void stop(node::Context&) override {}

  Time sample_at{}, fired_at{};

 private:
  node::Ports ports_;
  std::optional<Time> due_;
};

TEST(DdsDriver, ATimerAHandlerSetsSoonerThanTheMainThreadsSleepFiresOnTime) {
  auto driven = transport::open_participant("cyclonedds", 61);
  auto test = transport::open_participant("cyclonedds", 61);
  TimerAfterASample node;
  std::optional<int> code;
  std::thread runner([&] { code = node::run_on_dds(node, *driven, "", std::chrono::seconds(20)); });
  auto writer = test->writer<wire::ScoutAction>(kTopic, topics::data_qos());
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (writer.matched() < 1 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  std::this_thread::sleep_for(300ms);  // the node has started; with no timer its main thread sleeps up to 1 s
  writer.write({0, 1, 1, 0});
  runner.join();
  EXPECT_EQ(code, 7);
  const auto after_ms = std::chrono::duration_cast<std::chrono::milliseconds>(node.fired_at - node.sample_at).count();
  EXPECT_GE(after_ms, 50);
  EXPECT_LT(after_ms, 400) << "the timer waited out the main thread's sleep";
}

}  // namespace
