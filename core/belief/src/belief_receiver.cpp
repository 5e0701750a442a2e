#include "gs/belief/belief_receiver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace gs {

namespace {

std::vector<Cell> cells_of(const Fields& f, int first, int count) {
  std::vector<Cell> out;
  for (int i = first; i < first + count; ++i)
    out.push_back(Cell{f[static_cast<size_t>(2 * i)], f[static_cast<size_t>(2 * i + 1)]});
  return out;
}

uint64_t state_key(const WorldRules& w, Fields& scratch) {
  w.observe(scratch);
  uint64_t key = static_cast<uint64_t>(w.items_in_play());
  for (uint8_t v : scratch) key = hash_combine(key, v);
  return key;
}

// A child this far below the best is dropped; one a further 37 below any other
// leaves its weight bit for bit when merged into it (1 + e^-40 == 1 in a double).
constexpr double kPruned = 50;
constexpr double kBeyondReach = kPruned + 40;

// The votes' correlation with a codeword, sum of soft[j] * (+1 for a 1, -1 for a 0):
// twice the votes on its ones less all the votes, the ones found a word at a time
// (a scout scores every hypothesis against every frame).
int agreement(const BitFrame& coded, const std::vector<int>& soft) {
  const int all = std::accumulate(soft.begin(), soft.begin() + coded.size(), 0);
  int on_ones = 0;
  for (int w = 0; w < coded.word_count(); ++w)
    for (uint64_t bits = coded.word(w); bits != 0;) {
      const int b = __builtin_clzll(bits);  // bit 64 w + b of the frame, most significant first
      on_ones += soft[static_cast<size_t>(64 * w + b)];
      bits ^= (1ULL << 63) >> b;
    }
  return 2 * on_ones - all;
}

double log_sum_exp(double a, double b) {
  const double hi = std::max(a, b);
  return hi + std::log(std::exp(a - hi) + std::exp(b - hi));
}

}  // namespace

BeliefReceiver::BeliefReceiver(const WorldSpec& world, int index, const CodedLink& link, const CodedLink* tracking,
                               std::vector<std::shared_ptr<const QNetwork>> nets, const BeliefParams& params)
    : spec_(world),
      index_(index),
      full_(link),
      tracking_code_(tracking ? std::make_unique<Code>(*tracking) : nullptr),
      nets_(std::move(nets)),
      params_(params),
      peer_locked_(static_cast<size_t>(world.scouts), false),
      frame_soft_(static_cast<size_t>(std::max(link.coded_bits(), tracking ? tracking->coded_bits() : 0)), 0),
      sum_soft_(static_cast<size_t>(link.coded_bits()), 0),
      actions_(static_cast<size_t>(world.scouts), Action::Stay) {
  if (static_cast<int>(nets_.size()) != world.scouts)
    throw std::invalid_argument("belief receiver: " + std::to_string(nets_.size()) + " networks for " +
                                std::to_string(world.scouts) + " scouts (a peer's action is predicted by its own)");
  // A joint team: every peer's file holds the one network (its role aside), so each
  // hypothesis evaluates it once for all peers, not once a peer.
  one_team_network_ = std::all_of(nets_.begin(), nets_.end(), [&](const auto& net) {
    return net->joint().scouts == world.scouts && net->same_weights(*nets_.front());
  });
  if (params.beam < 1) throw std::invalid_argument("belief receiver: beam must be at least 1");
  if (!(params.deviation > 0 && params.deviation < 1))
    throw std::invalid_argument("belief receiver: deviation must be in (0, 1)");
}

void BeliefReceiver::begin_episode(uint64_t episode) {
  acted_on_.clear();
  peer_escapes_.clear();
  for (int j = 0; j < spec_.scouts; ++j) peer_escapes_.push_back(params_.peer_escape.episode_rng(j, episode));
  tracking_ = false;
  locked_now_ = lost_now_ = false;
  std::fill(peer_locked_.begin(), peer_locked_.end(), false);
  std::fill(sum_soft_.begin(), sum_soft_.end(), 0);
  frames_summed_ = votes_summed_ = 0;
  unexplained_ = 0;
  beam_.clear();
}

bool BeliefReceiver::team_locked() const {
  // Its own lock is tracking_; its entry in peer_locked_ stays false and is skipped.
  for (int j = 0; j < spec_.scouts; ++j)
    if (j != index_ && !peer_locked_[static_cast<size_t>(j)]) return false;
  return tracking_;
}

void BeliefReceiver::on_peer_lock(int scout, bool locked) {
  if (scout >= 0 && scout < spec_.scouts && scout != index_) peer_locked_[static_cast<size_t>(scout)] = locked;
}

int BeliefReceiver::correlation(Code& code, const WorldRules& w, const std::vector<int>& soft) {
  w.observe(fields_);
  code.link.codeword(fields_, w.items_in_play(), coded_);
  return agreement(coded_, soft);
}

bool BeliefReceiver::try_lock() {
  full_.decoder.decode(sum_soft_.data(), message_);
  if (!decode_compact(full_.link.layout(), message_, decoded_)) return false;
  const int agents = 1 + spec_.scouts;
  WorldRules w(spec_);
  try {  // the CRC passed; the state must also be one the world allows
    w.place(Cell{decoded_.fields[0], decoded_.fields[1]}, cells_of(decoded_.fields, 1, spec_.scouts),
            cells_of(decoded_.fields, agents, decoded_.items_in_play));
  } catch (const std::invalid_argument&) {
    return false;
  }
  // The flip rate the summed frames show against the decoded codeword.
  const int votes = votes_summed_;
  const int corr = correlation(full_, w, sum_soft_);
  flip_rate_ = std::clamp(0.5 * (votes - corr) / votes, 0.002, 0.45);
  spread_ = flip_rate_ * (1 - flip_rate_) * frames_summed_ / votes;
  beam_.clear();
  beam_.push_back({std::move(w), 0.0});
  return true;
}

void BeliefReceiver::weigh(Code& code, const std::vector<int>& soft, int votes) {
  // log P(frame | h) = const + (lambda / 2) * correlation, lambda = ln((1 - p) / p).
  const double half_lambda = 0.5 * std::log((1 - flip_rate_) / flip_rate_);
  int best_corr = -votes - 1;
  for (auto& h : beam_) {
    const int corr = correlation(code, h.world, soft);
    h.log_weight += half_lambda * corr;
    best_corr = std::max(best_corr, corr);
  }
  std::sort(beam_.begin(), beam_.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  const double top = beam_.front().log_weight;
  for (auto& h : beam_) h.log_weight -= top;
  // Is the frame explained? The best hypothesis's mismatches against the flip rate,
  // first by the binomial spread of an independent channel (cheap, and all a quiet
  // frame needs), then, for a frame past it, by the frame's own decoding: one that
  // passes the CRC and beats every hypothesis says the world is not what the beam
  // thinks; one that does not is judged against the spread seen so far, which a
  // bursty channel widens.
  const double mismatch = 0.5 * (votes - best_corr) / votes;
  const double binomial = std::sqrt(flip_rate_ * (1 - flip_rate_) / votes);
  const double deviation = mismatch - flip_rate_;
  bool contradicted = false, unexplained = false;
  if (deviation > params_.lost_sigmas * binomial) {
    code.decoder.decode(soft.data(), message_);
    if (decode_compact(code.link.layout(), message_, decoded_)) {
      if (code.link.layout().scouts_only) {  // the statics are the beam's: only the scouts can contradict it
        beam_.front().world.observe(fields_);
        for (int f = 0; f < 2; ++f) decoded_.fields[static_cast<size_t>(f)] = fields_[static_cast<size_t>(f)];
        for (size_t f = static_cast<size_t>(2 + 2 * spec_.scouts); f < fields_.size(); ++f) decoded_.fields[f] = fields_[f];
        decoded_.items_in_play = beam_.front().world.items_in_play();
      }
      code.link.codeword(decoded_.fields, decoded_.items_in_play, coded_);
      contradicted = agreement(coded_, soft) > best_corr;
    }
    unexplained = contradicted || deviation > params_.lost_sigmas * std::sqrt(std::max(spread_, binomial * binomial));
  }
  unexplained_ = contradicted ? unexplained_ + 2 : unexplained ? unexplained_ + 1 : 0;
  if (!contradicted) {  // the channel may drift: follow its rate and spread
    flip_rate_ = std::clamp(0.9 * flip_rate_ + 0.1 * mismatch, 0.002, 0.45);
    spread_ = 0.9 * spread_ + 0.1 * deviation * deviation;
  }
}

bool BeliefReceiver::receive(const BitFrame* copies, const BitFrame* erased, int count) {
  locked_now_ = lost_now_ = false;
  // While the whole team is locked the guide sends tracking frames (when it has them).
  Code& code = team_locked() && tracking_code_ ? *tracking_code_ : full_;
  std::fill(frame_soft_.begin(), frame_soft_.end(), 0);
  code.link.gather(copies, erased, count, frame_soft_.data());
  int votes = count * code.link.block_bits();  // the bits that voted: erased ones abstain
  if (erased)
    for (int c = 0; c < count; ++c)
      for (int w = 0; w < erased[c].word_count(); ++w) votes -= __builtin_popcountll(erased[c].word(w));
  votes = std::max(votes, 1);
  if (!tracking_) {
    for (size_t j = 0; j < sum_soft_.size(); ++j) sum_soft_[j] += frame_soft_[j];
    ++frames_summed_;
    votes_summed_ += votes;
    if (try_lock()) {
      tracking_ = locked_now_ = true;
      unexplained_ = 0;
    }
    return tracking_;
  }
  weigh(code, frame_soft_, votes);
  if (unexplained_ >= 2) {  // lost: sync again from this frame, with the team holding still
    tracking_ = false;
    lost_now_ = true;
    // Sync again from this frame if it carried the full state; a tracking frame
    // does not add to the sum (the next ones are full: the team hears of the loss).
    const bool full = &code == &full_;
    std::copy_n(frame_soft_.begin(), sum_soft_.size(), sum_soft_.begin());
    if (!full) std::fill(sum_soft_.begin(), sum_soft_.end(), 0);
    frames_summed_ = full ? 1 : 0;
    votes_summed_ = full ? votes : 0;
    beam_.clear();
    return false;
  }
  return unexplained_ == 0;
}

void BeliefReceiver::receive_erasure() { locked_now_ = lost_now_ = false; }

const Fields* BeliefReceiver::observation() {
  if (!team_locked()) return nullptr;
  beam_.front().world.observe(fields_);
  return &fields_;
}

void BeliefReceiver::acted(Action taken) {
  // Until the whole team is locked every scout holds still: nothing changes.
  if (!team_locked()) return;
  beam_.front().world.observe(fields_);
  const uint64_t acted_on = EscapeRule::key(fields_);
  branch(taken);
  ++acted_on_[acted_on];
}

int BeliefReceiver::repeats(const Fields& observation) const {
  if (!params_.peer_escape.enabled) return 0;
  const auto it = acted_on_.find(EscapeRule::key(observation));
  return it == acted_on_.end() ? 0 : it->second;
}

void BeliefReceiver::predict(Action own, int times_seen, std::vector<Action>& predicted) const {
  int team_output = -1;
  for (int j = 0; j < spec_.scouts; ++j) {
    Action& out = predicted[static_cast<size_t>(j)];
    const QNetwork& net = *nets_[static_cast<size_t>(j)];
    if (j == index_) {
      out = own;
    } else if (times_seen > 0 && !EscapeRule::ranked(net, times_seen)) {
      Rng draw = peer_escapes_[static_cast<size_t>(j)];  // the peer's next draw; the track acted on moves it on
      out = EscapeRule::draw(draw);
    } else if (!one_team_network_) {
      out = net.greedy(fields_, times_seen);
    } else {
      if (team_output < 0) team_output = net.greedy_output(fields_, times_seen);
      out = net.action_of_output(team_output);
    }
  }
}

void BeliefReceiver::branch(Action own) {
  const double keep = std::log(1 - params_.deviation);
  const double other = std::log(params_.deviation / (kActionCount - 1));
  children_.clear();
  std::unordered_map<uint64_t, size_t> seen;
  double top_child = -std::numeric_limits<double>::infinity();
  auto add = [&](const Hypothesis& parent, const std::vector<Action>& actions, double log_prior) {
    Hypothesis child{parent.world, parent.log_weight + log_prior};
    child.world.step(actions);
    if (child.world.done()) return;  // the episode would have ended: no frame would follow
    const uint64_t key = state_key(child.world, fields_);
    const auto [it, fresh] = seen.emplace(key, children_.size());
    if (fresh) children_.push_back(std::move(child));
    else children_[it->second].log_weight = log_sum_exp(children_[it->second].log_weight, child.log_weight);
    top_child = std::max(top_child, children_[it->second].log_weight);
  };
  std::vector<Action> predicted(static_cast<size_t>(spec_.scouts));
  // Where the team meets a state it acted on, every peer escapes (EscapeRule: its next
  // random action, or a joint team's next-ranked one); the track the scout acts on
  // says whose generators moved on.
  const int team_repeats = [&] {
    beam_.front().world.observe(fields_);
    return repeats(fields_);
  }();
  for (const Hypothesis& h : beam_) {
    // The beam is sorted: once a parent's likeliest child would fall kBeyondReach
    // below the best child so far, so would every later parent's. Such children
    // could never survive the cut below (top - kPruned), and merged into one that
    // does they would not move its weight by a bit (a log-sum-exp term e^-40 below
    // the other vanishes in a double), so the beam comes out as it would from
    // branching them all (up to the order of exactly tied children, which std::sort
    // leaves open either way): the same episodes, without their networks and steps.
    if (h.log_weight + keep * (spec_.scouts - 1) < top_child - kBeyondReach) break;
    h.world.observe(fields_);
    const int times_seen = repeats(fields_);
    predict(own, times_seen, predicted);
    add(h, predicted, keep * (spec_.scouts - 1));
    // One peer off its predicted action (two at once are rarer than the beam keeps).
    for (int j = 0; j < spec_.scouts; ++j) {
      if (j == index_) continue;
      actions_ = predicted;
      for (int a = 0; a < kActionCount; ++a) {
        const Action alt = action_from_index(a);
        if (alt == predicted[static_cast<size_t>(j)]) continue;
        actions_[static_cast<size_t>(j)] = alt;
        add(h, actions_, keep * (spec_.scouts - 2) + other);
      }
    }
  }
  for (int j = 0; team_repeats > 0 && j < spec_.scouts; ++j)
    if (!EscapeRule::ranked(*nets_[static_cast<size_t>(j)], team_repeats)) EscapeRule::draw(peer_escapes_[static_cast<size_t>(j)]);
  if (children_.empty()) {  // every branch ends the episode: keep the beam for the frame that says otherwise
    return;
  }
  std::sort(children_.begin(), children_.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  if (static_cast<int>(children_.size()) > params_.beam) children_.erase(children_.begin() + params_.beam, children_.end());
  const double top = children_.front().log_weight;
  while (children_.size() > 1 && children_.back().log_weight < top - kPruned) children_.pop_back();
  beam_.swap(children_);
}

}  // namespace gs
