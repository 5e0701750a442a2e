#pragma once
// One scout's imitation learner: an MLP fitted so that the argmax of its outputs is
// the expert's action for that scout (softmax cross-entropy, explicit backward,
// Adam, seeded minibatches). Its outputs are logits, not Q-values. LibTorch stays
// in imitation.cpp: this header is torch-free.
#include <cstdint>
#include <memory>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/agent/train_spec.h"
#include "gs/base/geometry.h"

namespace gs {

// States as the scouts observe them (raw coordinates, one row each) and, per row,
// the expert's action for every scout; with optimal sets, also every joint action
// that starts an optimal plan (a bit per joint action index).
class LabelledStates {
 public:
  LabelledStates(int inputs, int scouts, bool optimal_sets = false);

  // Throws std::invalid_argument when the sizes do not fit, or a set is missing or
  // given where the rows keep none.
  // `optimal_set`: joint action indices (joint_index).
  void add(const Fields& observation, const std::vector<Action>& joint, const std::vector<int>* optimal_set = nullptr);

  int inputs() const { return inputs_; }
  int scouts() const { return scouts_; }
  long rows() const { return static_cast<long>(labels_.size()) / scouts_; }
  const std::vector<float>& fields() const { return fields_; }     // rows x inputs
  const std::vector<int64_t>& labels() const { return labels_; }   // rows x scouts, action indices
  bool has_optimal_sets() const { return set_words_ > 0; }
  // Whether joint action index `joint` is in row `row`'s optimal set.
  bool in_optimal_set(long row, int joint) const {
    return optimal_[static_cast<size_t>(row) * set_words_ + static_cast<size_t>(joint) / 64] >> (joint % 64) & 1u;
  }

 private:
  int inputs_, scouts_;
  size_t set_words_;  // 64-bit words of a row's set, 0 without sets
  std::vector<float> fields_;
  std::vector<int64_t> labels_;
  std::vector<uint64_t> optimal_;
};

class ImitationLearner {
 public:
  // Initialised as torch.nn.Linear is, from our own generator (like DqnLearner).
  // `input_scale` multiplies the coordinates while training; network() folds it in.
  ImitationLearner(int inputs, int actions, const std::vector<int>& hidden, double input_scale,
                   const ImitationParams& params, uint64_t seed);
  ~ImitationLearner();
  ImitationLearner(ImitationLearner&&) noexcept;
  ImitationLearner& operator=(ImitationLearner&&) noexcept;

  // The labels of a joint network: every scout's action in one index (scout 1's the
  // lowest base-5 digit, as JointRole reads it).
  static constexpr int kJoint = -1;

  // params.epochs passes over `states` in a seeded random order, in minibatches of
  // params.batch (or every row, when fewer), on the labels of scout `scout`
  // (0-based, or kJoint). Adam's moments carry over from one fit to the next.
  // A joint fit on states with optimal sets minimises -log of the probability the
  // network gives the whole set (any optimal joint action will do), not of one label.
  void fit(const LabelledStates& states, int scout);
  // The share of rows where the argmax is the label (in the set, for a joint
  // network on states with optimal sets).
  double accuracy(const LabelledStates& states, int scout) const;

  int best_output(const Fields& observation) const;  // the argmax
  Action act(const Fields& observation) const { return action_from_index(best_output(observation)); }
  QNetwork network() const;                      // as deployed: raw coordinates in, logits out

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
