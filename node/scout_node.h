#pragma once
// A scout's logic. Its only inputs are the frames on its receive topic (what crossed
// the channel), episode start and end, its peers' feedback (belief), and its own
// actions: ScoutSettings has no world and no evaluation seed, and the policy seed
// START carries is one-way (gs/base/rng.h policy_seed), so nothing here can rebuild
// the world. It decodes (vote, check, recoverer; or belief), acts with its network,
// and acts on erasures when the link goes quiet.
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include "gs/scout/scout.h"
#include "gs/sim/modes.h"
#include "control_gate.h"
#include "drop_log.h"
#include "machine.h"
#include "roll.h"
#include "scout_learner.h"

namespace gs::node {

struct ScoutSettings {
  WorldSpec shape;  // the world's size and counts (the frame layout), never a world
  LinkSpec link;
  EvalMode mode = EvalMode::Crc;
  double p = 0;
  int id = 1;  // 1..scouts
  std::vector<std::shared_ptr<const QNetwork>> nets;  // every scout's: belief predicts peers with theirs
  Time stats_every = std::chrono::milliseconds(500);
  // A frame this late is taken as lost (the link is down): act on the recoverer. Less
  // than the env server's step timeout (2 s), more than the guide's wait for a dead
  // scout's signal (1 s), so a healthy link never gets here.
  Time erasure_after = std::chrono::milliseconds(1500);
  Time peer_timeout = std::chrono::seconds(1);  // belief: a peer this late is taken as unchanged
  // Training (launch/run --train): the learner chooses every action and learns from
  // each frame; null, the scout acts with its network (nets). START carries the
  // learners' seed (this scout's is learner_seed(it, id - 1)) and the episode's ε.
  LearnerMaker learner;
  long checkpoint_every = 1000;  // episodes between the learner's checkpoints
  long view_every = 0;  // every view_every-th episode, what it made of each frame goes to gs/view/scout (0: none)
};

class ScoutNode : public Node {
 public:
  explicit ScoutNode(ScoutSettings settings);
  enum InPort { kFrames, kControl, kFirstPeer };  // belief: each peer's feedback from kFirstPeer on
  enum OutPort { kAction, kAdjust, kControlOut, kStats, kView, kFeedback };

  const Ports& ports() const override { return ports_; }
  void start(Context& cx) override;
  void on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) override;
  std::optional<Time> next_timer() const override;
  void on_timer(Context& cx) override;
  void stop(Context& cx) override;

 private:
  using StepKey = std::pair<uint32_t, uint32_t>;  // (episode, step)
  void on_frame(const wire::LinkFrame& f, Context& cx);
  void hold_early(const wire::LinkFrame& f, Context& cx);
  void act_on(const wire::LinkFrame& f, Context& cx);
  void on_peer(const wire::CopyAdjust& a, Context& cx);
  void on_control(const wire::EpisodeControl& c, const transport::SampleOrigin& from, Context& cx);
  void begin_episode(const wire::EpisodeControl& c, Context& cx);
  void begin_learning(const wire::EpisodeControl& c, Context& cx);
  void build_scout(uint64_t policy_seed, Context& cx);
  void after_receive(uint32_t episode, uint32_t step, Context& cx);
  void try_decide(bool timed_out, Context& cx);
  void act_now(StepKey at, Context& cx);
  Action learn_and_choose();
  Action decide(StepKey at, Context& cx);
  void learn_ending();
  void act_on_erasure(Context& cx);

  ScoutSettings s_;
  std::string rx_topic_;  // its receive topic, as drops name it
  Ports ports_;
  ModeLink link_;
  bool exchange_ = false;  // belief: peers' locks decide whether the team moves
  int frame_bits_ = 0, max_copies_ = 0;
  std::unique_ptr<Scout> scout_;  // built at the first START, with its policy seed
  // Training: the learner, ε of the episode, what it last acted on, the frame in hand's ending.
  struct Acted {
    Fields observation;
    Action action;
  };
  std::unique_ptr<ScoutLearner> learner_;
  double epsilon_ = 0;
  std::optional<Acted> acted_;
  wire::Ending ending_ = wire::Ending::Running;
  long next_checkpoint_ = 0;
  uint32_t episodes_learned_ = 0;  // episodes whose last frame it learned from
  std::optional<uint64_t> policy_seed_;
  ControlGate gate_;
  Roll roll_;
  DropLog drops_;
  std::optional<uint32_t> episode_;       // the episode in progress
  std::optional<uint32_t> last_started_;  // the last episode started
  std::deque<wire::LinkFrame> early_;     // frames that came before their episode's START
  std::vector<BitFrame> copies_, erased_;
  std::optional<uint32_t> next_step_;    // the step whose frame is due in the running episode
  std::optional<uint32_t> last_framed_;  // the last step acted on with its frame
  Time due_since_{};
  bool erasing_ = false;
  std::map<StepKey, std::map<uint16_t, Feedback>> peer_feedback_;  // what peers said, by step and scout
  std::optional<StepKey> awaiting_;  // the step taken in, whose decision waits for the peers
  Time awaiting_since_{}, next_stats_{};
};

}  // namespace gs::node
