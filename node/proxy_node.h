#pragma once
// The channel proxy's logic: the only bridge from the guide's transmit topic to each
// scout's receive topic. It corrupts every copy of every frame with the channel
// model, per receiver, with the library's counter-based noise (so the flips equal
// gs-eval's), takes channel changes (gsctl noise) at the next frame, and publishes
// what it did per scout. The last change is kept in a ChannelMemory: the command's
// sample is gone by the time a proxy restarts, so a restarted proxy reads it back.
#include <memory>
#include <optional>

#include "gs/link/channel.h"
#include "gs/sim/modes.h"
#include "control_gate.h"
#include "drop_log.h"
#include "machine.h"

namespace gs::node {

class ChannelMemory {
 public:
  virtual ~ChannelMemory() = default;
  // The last command kept, if any; throws std::runtime_error, saying what and where,
  // when what was kept cannot be read.
  virtual std::optional<wire::ChannelControl> read() = 0;
  virtual void keep(const wire::ChannelControl& command) = 0;
};

struct ProxySettings {
  WorldSpec world;
  LinkSpec link;
  ChannelSpec channel;  // its p is the mode's (norm: 0)
  uint64_t noise_seed = 1;
  EvalMode mode = EvalMode::Crc;
  Time stats_every = std::chrono::milliseconds(500);
};

class ProxyNode : public Node {
 public:
  // memory may be null: nothing is kept.
  ProxyNode(const ProxySettings& settings, ChannelMemory* memory);
  enum InPort { kTx, kControl, kChannelControl };
  // Out ports: each scout's rx (0..M-1), then these.
  int control_port() const { return s_.world.scouts; }
  int stats_port() const { return s_.world.scouts + 1; }

  const Ports& ports() const override { return ports_; }
  void start(Context& cx) override;
  void on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) override;
  std::optional<Time> next_timer() const override { return next_stats_; }
  void on_timer(Context& cx) override;
  void stop(Context& cx) override;

 private:
  struct PerScout {
    uint64_t frames = 0, bits = 0, flipped = 0;
  };
  std::string take(const wire::ChannelControl& command);
  void take_back_kept(Context& cx);
  void on_command(const wire::ChannelControl& command, Context& cx);
  void forward(const wire::LinkFrame& f, Context& cx);
  void publish_stats(Context& cx);

  ProxySettings s_;
  ChannelMemory* memory_;
  Ports ports_;
  int frame_bits_ = 0;
  std::unique_ptr<ChannelModel> channel_;
  uint64_t noise_seed_ = 0;
  ControlGate gate_;
  DropLog drops_;
  std::vector<PerScout> counts_;
  std::vector<BitFrame> copies_, noisy_, erased_;
  wire::LinkFrame out_;
  std::optional<uint32_t> last_sequence_;
  bool channel_changed_ = false;
  uint32_t last_episode_ = 0, last_step_ = 0;
  Time next_stats_{};
};

}  // namespace gs::node
