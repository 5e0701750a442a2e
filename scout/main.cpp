// gs-scout --id N: one scout as a process. Its only inputs are the frames on its
// receive topic (what crossed the channel), episode start/end, and its own
// actions: it holds a gs::Scout, which cannot see the world by construction.
#include <deque>
#include <map>
#include <optional>

#include "cli/main_guard.h"
#include "gs/link/vote.h"
#include "gs/scout/scout.h"
#include "gs/sim/evaluation.h"
#include "drop_log.h"
#include "link_wire.h"
#include "node.h"
#include "roll.h"

namespace {

using namespace gs;

// gs-eval's default: every scout escapes loops, seeded by the run's evaluation seed.
EscapeRule escape_rule(const node::Options& o) { return EscapeRule{true, o.seed}; }

std::unique_ptr<Policy> make_policy(const node::Options& o, int index,
                                    const std::vector<std::shared_ptr<const QNetwork>>& nets) {
  if (o.mode == EvalMode::Random) return std::make_unique<RandomPolicy>(o.seed, index);
  // The same network as gs-eval's scout `index`, loaded from the same file.
  return std::make_unique<GreedyPolicy>(nets.at(static_cast<size_t>(index)), escape_rule(o), index);
}

using StepKey = std::pair<uint32_t, uint32_t>;  // (episode, step)

const std::string kUsage = std::string(
    "usage: gs-scout --config FILE --id I [options]\n"
    "  A scout: takes the noisy copies of its frame, decodes (vote, check, recoverer; or\n"
    "  belief), acts with its network. It never sees the world state.\n"
    "  Topics: reads gs/link/rx/<I>, gs/link/feedback/<peers>, gs/episode/control; writes\n"
    "  gs/scout/action, gs/link/copy_adjust, gs/link/feedback/<I>, gs/scout/stats.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --id I           this scout's id, 1..scouts (required)\n"
    "  --stats-ms MS    how often it publishes ScoutStats (default 500)\n"
    "  --erasure-ms MS  a frame this late is taken as lost (default 1500)\n"
    "  --peer-ms MS     belief: a peer's feedback this late is taken as unchanged (default 1000)\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"id", "stats-ms", "erasure-ms", "peer-ms"}), {});
  const node::Options o = node::parse_options(args);
  const int scouts = o.config.world.scouts;
  const int id = static_cast<int>(args.integer("id", 0, 1, scouts));
  if (!args.value("id")) throw cli::UsageError("--id is required (1 to " + std::to_string(scouts) + ")");
  const auto stats_every = std::chrono::milliseconds(args.integer("stats-ms", 500, 10, 600000));
  // A frame this late is taken as lost (the link is down): act on the recoverer. Less
  // than the env server's step timeout (2 s), more than the guide's wait for a dead
  // scout's signal (1 s), so a healthy link never gets here.
  const auto erasure_after = std::chrono::milliseconds(args.integer("erasure-ms", 1500, 1, 600000));
  // A belief scout acts once every peer's feedback for the step is in (their locks
  // decide whether the team moves); a peer silent this long is taken as unchanged.
  const auto peer_timeout = std::chrono::milliseconds(args.integer("peer-ms", 1000, 1, 600000));
  const int index = id - 1;
  node::init_log("gs-scout-" + std::to_string(id));
  node::Inbox inbox;
  node::handle_termination([&] { inbox.close(); });
  auto dds = transport::open_participant(o.vendor, o.domain);
  node::log("vendor %s, domain %d, config %s, mode %s, model %s", dds->vendor(), o.domain, o.config.source.c_str(),
            mode_name(o.mode), o.config.model_dir.c_str());

  ModeLink link = link_for_mode(o.mode, o.config.world, o.config.link, o.p);
  // Every scout's network: a belief scout predicts each peer with the peer's own.
  const auto nets = mode_needs_model(o.mode) ? load_model(o.config.model_dir, scouts)
                                             : std::vector<std::shared_ptr<const QNetwork>>{};
  Scout scout(index, make_receiver(o.mode, link, o.config.world, o.config.link, index, nets, escape_rule(o)),
              link.copies->clone(), make_policy(o, index, nets));
  const bool exchange = mode_locks(o.mode);
  const int frame_bits = link.frame_bits();

  auto actions = dds->writer<wire::ScoutAction>(topics::kScoutAction, topics::data_qos());
  auto adjusts = dds->writer<wire::CopyAdjust>(topics::kCopyAdjust, topics::data_qos());
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto stats = dds->writer<wire::ScoutStats>(topics::kScoutStats, topics::stats_qos());
  auto frames = inbox.subscribe<wire::LinkFrame>(*dds, topics::link_rx(id), topics::data_qos());
  auto controls = inbox.subscribe_control(*dds);
  // Belief: this scout's feedback to its peers, and theirs, on per-scout topics.
  std::optional<transport::Writer<wire::CopyAdjust>> feedback_out;
  std::vector<std::unique_ptr<transport::Subscription>> peers;
  if (exchange) {
    feedback_out.emplace(dds->writer<wire::CopyAdjust>(topics::link_feedback(id), topics::data_qos()));
    for (int peer = 1; peer <= scouts; ++peer)
      if (peer != id) peers.push_back(inbox.subscribe<wire::CopyAdjust>(*dds, topics::link_feedback(peer), topics::data_qos()));
  }
  auto peers_matched = [&] {
    for (const auto& p : peers)
      if (p->matched() < 1) return false;
    return !feedback_out || feedback_out->matched() >= scouts - 1;
  };
  const bool matched = node::wait_until(
      [&] {
        return actions.matched() >= 1 && adjusts.matched() >= 1 && frames->matched() >= 1 && controls->matched() >= 1 &&
               peers_matched();
      },
      [&] {
        return "env server " + std::to_string(actions.matched()) + "/1, guide " + std::to_string(adjusts.matched()) +
               "/1, proxy " + std::to_string(frames->matched()) + "/1";
      },
      std::chrono::seconds(60), inbox);
  if (!matched) return inbox.closed() ? 0 : 3;
  control.write(node::ready(static_cast<uint16_t>(id)));
  node::log("ready");

  std::optional<uint32_t> episode;       // the episode in progress
  std::optional<uint32_t> last_started;  // the last episode started
  std::deque<wire::LinkFrame> early;  // frames that came before their episode's START
  std::vector<BitFrame> copies, erased;
  node::DropLog drops;
  const std::string rx_topic = topics::link_rx(id);
  std::optional<uint32_t> next_step;    // the step whose frame is due in the running episode
  std::optional<uint32_t> last_framed;  // the last step acted on with its frame
  auto due_since = std::chrono::steady_clock::now();
  bool erasing = false;
  std::map<StepKey, std::map<uint16_t, Feedback>> peer_feedback;  // what peers said, by step and scout
  std::optional<StepKey> awaiting;  // the step taken in, whose decision waits for the peers
  std::vector<uint16_t> peer_ids;
  for (int peer = 1; peer <= scouts; ++peer)
    if (peer != id) peer_ids.push_back(static_cast<uint16_t>(peer));
  node::Roll roll(peer_ids);        // whose feedback a decision waits for
  auto awaiting_since = std::chrono::steady_clock::now();
  auto act_now = [&](StepKey at) {
    const Action a = scout.decide();
    actions.write({at.first, at.second, static_cast<uint16_t>(id), static_cast<uint8_t>(action_index(a))});
    next_step = at.second + 1;
    due_since = std::chrono::steady_clock::now();
  };
  // The step's feedback is out; act now, or once every peer's is in (or late).
  auto after_receive = [&](uint32_t ep, uint32_t step) {
    const Feedback& f = scout.feedback();
    const wire::CopyAdjust signal{ep, step, static_cast<uint16_t>(id), scout.last_passed(),
                                  static_cast<uint8_t>(f.copies), f.locked};
    adjusts.write(signal);
    if (feedback_out) feedback_out->write(signal);
    if (!exchange) return act_now({ep, step});
    awaiting = StepKey{ep, step};
    awaiting_since = std::chrono::steady_clock::now();
  };
  auto try_decide = [&](bool timed_out) {
    if (!awaiting) return;
    auto& heard = peer_feedback[*awaiting];
    auto spoke = [&](uint16_t peer) { return heard.count(peer) > 0; };
    if (roll.waiting(spoke) && !timed_out) return;
    if (timed_out)
      for (uint16_t peer : roll.time_out(spoke))
        node::log("episode %u step %u: no feedback from scout %u in %lld ms; acting on its last lock, not waiting "
                  "for it until it is heard again", awaiting->first, awaiting->second, peer,
                  static_cast<long long>(peer_timeout.count()));
    for (const auto& [peer, f] : heard) scout.on_peer_feedback(peer - 1, f);  // V comes in the frame header
    const StepKey at = *awaiting;
    awaiting.reset();
    peer_feedback.erase(peer_feedback.begin(), peer_feedback.upper_bound(at));
    act_now(at);
  };
  // The coded link's frames are at most its cap of blocks.
  const int max_copies = link.coded ? link.coded->max_copies() : kMaxCopies;
  auto act_on = [&](const wire::LinkFrame& f) {
    if (const std::string bad = unpack_copies(f, frame_bits, copies, &erased); !bad.empty())
      return drops.drop(rx_topic, bad);
    if (f.copies > max_copies)
      return drops.drop(rx_topic, "copies: " + std::to_string(f.copies) + " blocks, at most " + std::to_string(max_copies));
    // A frame for a step already acted on with its frame is stale. One for a step
    // acted on as lost is not: the env server may not have moved on (it was waiting
    // for another scout), so act on it, and the lockstep is whole again.
    if (last_framed && f.step <= *last_framed)
      return drops.drop(rx_topic, "step: " + std::to_string(f.step) + " was acted on already");
    last_framed = f.step;
    if (erasing) {
      node::log("frames again from episode %u step %u", f.episode, f.step);
      erasing = false;
    }
    // Another scout's broadcast shows as a new V in the frame: adopt it.
    if (f.copies != scout.copies()) scout.on_adjust(f.copies);
    scout.receive(copies.data(), f.copies, erased.empty() ? nullptr : erased.data());
    after_receive(f.episode, f.step);
    try_decide(false);
  };
  auto publish_stats = [&] {
    const ScoutCounters& n = scout.counters();
    stats.write({static_cast<uint16_t>(id), static_cast<uint64_t>(n.frames), static_cast<uint64_t>(n.failures),
                 static_cast<uint8_t>(scout.copies())});
  };
  inbox.dispatch([&](node::Event& event) {
    if (auto* f = std::get_if<wire::LinkFrame>(&event)) {
      if (!episode || f->episode != *episode) {
        // A frame may overtake its episode's START (they come by different paths):
        // keep it, if well formed and of the next episode, until then.
        if (const std::string bad = unpack_copies(*f, frame_bits, copies); !bad.empty())
          return drops.drop(rx_topic, bad);
        const bool next = last_started ? f->episode == *last_started + 1 : true;
        if (!next || early.size() >= 64)
          return drops.drop(rx_topic, "episode: " + std::to_string(f->episode) + " is not running nor next");
        early.push_back(*f);
        return;
      }
      act_on(*f);
    } else if (auto* a = std::get_if<wire::CopyAdjust>(&event)) {
      const std::string topic = "gs/link/feedback/*";
      if (a->scout < 1 || a->scout > scouts || a->scout == id)
        return drops.drop(topic, "scout: " + std::to_string(a->scout) + ", not a peer (1 to " + std::to_string(scouts) +
                                     ", not " + std::to_string(id) + ")");
      const StepKey at{a->episode, a->step};
      roll.heard(a->scout);  // heard, even if late: wait for it again from the next step
      const bool past = episode && (a->episode < *episode ||
                                    (a->episode == *episode && next_step &&
                                     a->step < (awaiting ? awaiting->second : *next_step)));
      if (past)
        return drops.drop(topic, "episode/step: " + std::to_string(a->episode) + "/" + std::to_string(a->step) + " is past");
      if (peer_feedback.size() >= 256 && !peer_feedback.count(at))
        return drops.drop(topic, "episode/step: " + std::to_string(a->episode) + "/" + std::to_string(a->step) + " is too far ahead");
      peer_feedback[at][a->scout] = Feedback{0, a->locked};
      try_decide(false);
    } else if (auto* c = std::get_if<wire::EpisodeControl>(&event)) {
      if (c->kind > static_cast<uint8_t>(wire::ControlKind::Shutdown))
        return drops.drop(topics::kEpisodeControl, "kind: " + std::to_string(c->kind) + ", not 0 to 3");
      const auto kind = static_cast<wire::ControlKind>(c->kind);
      if (kind == wire::ControlKind::Start) {
        if (c->seed != o.seed)
          node::log("warning: the env server runs seed %llu, this scout %llu: runs will differ from gs-eval",
                    static_cast<unsigned long long>(c->seed), static_cast<unsigned long long>(o.seed));
        episode = c->episode;
        last_started = c->episode;
        scout.begin_episode(c->episode);
        awaiting.reset();
        peer_feedback.erase(peer_feedback.begin(), peer_feedback.lower_bound(StepKey{c->episode, 0}));
        next_step = 0;
        last_framed.reset();
        due_since = std::chrono::steady_clock::now();
        std::deque<wire::LinkFrame> waiting;
        waiting.swap(early);
        for (const auto& held : waiting)
          if (held.episode == *episode) act_on(held);
      } else if (kind == wire::ControlKind::End) {
        episode.reset();
        next_step.reset();
      } else if (kind == wire::ControlKind::Shutdown) {
        inbox.close();
      }
    } else if (auto* r = std::get_if<node::RefusedControl>(&event)) {
      drops.drop(topics::kEpisodeControl, r->why);
    }
  });
  auto last_stats = std::chrono::steady_clock::now();
  inbox.wait_closed(std::chrono::milliseconds(10), [&] {
    const auto now = std::chrono::steady_clock::now();
    if (awaiting && now - awaiting_since >= peer_timeout) try_decide(true);
    if (episode && next_step && !awaiting && now - due_since >= erasure_after) {
      if (!erasing)
        node::log("no frame for episode %u step %u in %lld ms: acting on erasures", *episode, *next_step,
                  static_cast<long long>(erasure_after.count()));
      erasing = true;
      scout.receive_erasure();
      after_receive(*episode, *next_step);
      try_decide(false);
    }
    if (now - last_stats >= stats_every) {
      last_stats = now;
      publish_stats();
    }
  });
  node::log("stopped: %ld frames voted, %ld failed the check, %ld steps acted on erasures; dropped: %s",
            scout.counters().frames, scout.counters().failures, scout.counters().erasures, drops.summary().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-scout", kUsage.c_str()}, argc, argv, run); }
