#pragma once
// A belief-tracking scout's receiver: a Bayesian filter over the world's state
// that uses only what crossed the link, its own actions, its peers' lock
// broadcasts and the world's rules (it runs a WorldRules of its own as a model,
// gs_rules: states it places from decoded bits, never one drawn from a seed; it
// is never handed the true world and does not link gs_world).
//
// Sync: every scout holds still until every scout has locked, so the state does
// not change and each frame is one more noisy copy of the same codeword; the
// votes add up across frames until the Viterbi decoder's answer passes the
// CRC-16 and describes a possible world. Then the scout locks and broadcasts it.
// Track: with every scout locked, the belief is a beam of hypotheses. After each
// action every hypothesis branches on the peers' actions (the action a peer's
// own network picks there, or, with a small prior, another), the world's rules
// give each child, and each frame weighs them by its likelihood under the
// channel. A frame whose own decoding beats every hypothesis, or two running that
// the best one cannot explain, mean the track is lost: the scout says so and the
// team syncs again. Peers that escape a loop are predicted by their escape rule: a
// looping team escapes all at once, which no one-peer deviation would explain.
#include <memory>
#include <unordered_map>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/link/coded_link.h"
#include "gs/link/convolutional.h"
#include "gs/scout/receiver.h"
#include "gs/world/rules.h"

namespace gs {

struct BeliefParams {
  int beam = 32;            // hypotheses kept while tracking
  double deviation = 0.05;  // prior probability that a peer does not take its network's action
  double lost_sigmas = 4;   // a frame is unexplained when the best hypothesis mismatches more than this many
                            // standard deviations above the channel's estimated flip rate
  // The loop escape the peers' policies follow (GreedyPolicy): a peer that meets an
  // observation the team already acted on takes its seeded random action, which
  // the beam then predicts instead of the network's (off: peers are pure greedy).
  EscapeRule peer_escape{false, 0};
};

struct Hypothesis {
  WorldRules world;  // the rules and one state they allow (no reset: a scout cannot draw the true world)
  double log_weight = 0;
};

class BeliefReceiver final : public Receiver {
 public:
  // nets: every scout's Q-network (a peer's predicted action comes from its own).
  // tracking: the link of the frames the guide sends while the whole team is locked
  // (the scouts' cells only), or null when every frame carries the full state.
  BeliefReceiver(const WorldSpec& world, int index, const CodedLink& link, const CodedLink* tracking,
                 std::vector<std::shared_ptr<const QNetwork>> nets, const BeliefParams& params);

  void begin_episode(uint64_t episode) override;
  int frame_bits() const override { return full_.link.block_bits(); }
  bool receive(const BitFrame* copies, const BitFrame* erased, int count) override;
  void receive_erasure() override;
  bool locked() const override { return tracking_; }
  bool locked_now() const { return locked_now_; }  // locked on this step's frame
  bool lost_now() const override { return lost_now_; }
  void on_peer_lock(int scout, bool locked) override;
  const Fields* observation() override;
  void acted(Action taken) override;

  bool tracking() const { return tracking_; }
  bool team_locked() const;
  // The beam, most likely first (tests: does the belief hold the true state?).
  const std::vector<Hypothesis>& hypotheses() const { return beam_; }
  double flip_rate() const { return flip_rate_; }  // the channel's p as estimated so far
  int frames_to_lock() const { return frames_summed_; }

 private:
  struct Code {  // one frame format: its link and its decoder
    explicit Code(const CodedLink& l) : link(l), decoder(l.layout().frame_bits()) {}
    CodedLink link;
    ViterbiDecoder decoder;
  };

  bool try_lock();
  void weigh(Code& code, const std::vector<int>& soft, int votes);
  void branch(Action own);
  int correlation(Code& code, const WorldRules& w, const std::vector<int>& soft);
  int repeats(const Fields& observation) const;  // times the team acted on it: > 0, a peer's policy escapes here
  // Each scout's predicted action on fields_ (`own` for this one): greedy, or on a
  // repeat its escape (EscapeRule).
  void predict(Action own, int times_seen, std::vector<Action>& predicted) const;

  WorldSpec spec_;
  int index_;
  Code full_;
  std::unique_ptr<Code> tracking_code_;
  std::vector<std::shared_ptr<const QNetwork>> nets_;
  bool one_team_network_ = false;  // every net the team's one joint network
  BeliefParams params_;

  bool tracking_ = false;
  bool locked_now_ = false, lost_now_ = false;
  std::vector<bool> peer_locked_;  // each peer's last broadcast lock
  std::vector<int> frame_soft_, sum_soft_;
  int frames_summed_ = 0;
  int votes_summed_ = 0;  // channel bits behind sum_soft_
  int unexplained_ = 0;  // consecutive frames the best hypothesis could not explain
  double flip_rate_ = 0.1;
  double spread_ = 0;  // running variance of a frame's mismatch rate about flip_rate_
  std::vector<Hypothesis> beam_, children_;
  BitFrame message_, coded_;
  CompactState decoded_;
  Fields fields_;
  std::vector<Action> actions_;
  std::unordered_map<uint64_t, int> acted_on_;  // the observations the team acted on this episode (as this scout saw them), how often
  std::vector<Rng> peer_escapes_;          // each peer's escape generator, as far as the track has used it
};

}  // namespace gs
