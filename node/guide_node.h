#pragma once
// The guide's logic: reads the world state, frames it, and sends V copies on the
// link's transmit topic, its only output. Before each frame it collects every
// scout's copy-adjust signal for the frame before, so V changes at the same step as
// in one process; a scout silent past the timeout is not waited for again until it
// signals (node::Roll).
#include <optional>
#include <set>

#include "gs/guide/guide.h"
#include "gs/sim/modes.h"
#include "control_gate.h"
#include "drop_log.h"
#include "machine.h"
#include "roll.h"

namespace gs::node {

// The team's last V adjust (a CopyAdjust's copies > 0), kept so that a restarted guide
// goes on with the run's V: the seed's V never shrinks, and a guide started again at 5
// could leave a crc run at 7 for good (its check failures stay under the 30 % that
// grow V). A file in the process (--copies-state), memory in the simulator.
class CopiesMemory {
 public:
  virtual ~CopiesMemory() = default;
  // None when nothing was kept; throws std::runtime_error, saying what and where, when
  // what was kept cannot be read.
  virtual std::optional<int> read() = 0;
  virtual void keep(int copies) = 0;
};

struct GuideSettings {
  WorldSpec world;
  LinkSpec link;
  EvalMode mode = EvalMode::Crc;
  double p = 0;
  Time adjust_timeout = std::chrono::seconds(1);  // how long frame t waits for frame t-1's signals
};

class GuideNode : public Node {
 public:
  explicit GuideNode(const GuideSettings& settings, CopiesMemory* memory = nullptr);
  enum InPort { kStates, kAdjusts, kControl };
  enum OutPort { kTx, kControlOut };

  const Ports& ports() const override { return ports_; }
  void start(Context& cx) override;
  void on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) override;
  std::optional<Time> next_timer() const override;
  void on_timer(Context& cx) override;
  void stop(Context& cx) override;

 private:
  struct Step {
    uint32_t episode = 0, step = 0;
    bool operator==(const Step& o) const { return episode == o.episode && step == o.step; }
  };
  std::string check_state(const wire::WorldState& s) const;
  std::string check_adjust(const wire::CopyAdjust& a) const;
  bool follows_last(const wire::WorldState& s) const;
  void try_send(bool timed_out, Context& cx);
  void send(const wire::WorldState& s, Context& cx);

  GuideSettings s_;
  CopiesMemory* memory_;
  std::string unreadable_;         // why memory_'s V could not be read, said at start
  std::optional<int> taken_back_;  // the V a restarted guide read back from memory_
  Ports ports_;
  ModeLink link_;
  Guide guide_;
  ControlGate gate_;
  Roll roll_;
  DropLog drops_;
  std::optional<Step> last_sent_;           // the frame whose adjust signals are awaited
  std::set<uint16_t> adjusted_;             // the scouts whose signal for it has come
  std::optional<wire::WorldState> pending_;  // a state waiting for those signals
  Time pending_since_{};
  wire::LinkFrame frame_;
  Fields fields_;
  long frames_sent_ = 0;
};

}  // namespace gs::node
