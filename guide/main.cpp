// gs-guide: the guide as a process. It reads the world state, frames it, and sends
// V copies on the link's transmit topic, its only output. Before each frame it
// collects every scout's copy-adjust signal for the frame before, so V changes at
// the same step as in one process.
#include <set>
#include <optional>

#include "cli/main_guard.h"
#include "gs/guide/guide.h"
#include "gs/link/vote.h"
#include "drop_log.h"
#include "link_wire.h"
#include "node.h"
#include "roll.h"

namespace {

using namespace gs;
using Clock = std::chrono::steady_clock;

struct Step {
  uint32_t episode = 0, step = 0;
  bool operator<(const Step& o) const { return episode != o.episode ? episode < o.episode : step < o.step; }
  bool operator==(const Step& o) const { return episode == o.episode && step == o.step; }
};

const std::string kUsage = std::string(
    "usage: gs-guide --config FILE [options]\n"
    "  Encodes each world state as the mode's frame and sends V copies of it.\n"
    "  Topics: reads gs/world/state, gs/link/copy_adjust, gs/episode/control; writes gs/link/tx.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --adjust-timeout-ms MS  how long frame t waits for every scout's CopyAdjust of frame t-1 (default 1000)\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"adjust-timeout-ms"}), {});
  const node::Options o = node::parse_options(args);
  const auto adjust_timeout = std::chrono::milliseconds(args.integer("adjust-timeout-ms", 1000, 1, 600000));
  node::init_log("gs-guide");
  node::Inbox inbox;
  node::handle_termination([&] { inbox.close(); });
  auto dds = transport::open_participant(o.vendor, o.domain);
  node::log("vendor %s, domain %d, config %s, mode %s", dds->vendor(), o.domain, o.config.source.c_str(),
            mode_name(o.mode));

  const int scouts = o.config.world.scouts;
  ModeLink link = link_for_mode(o.mode, o.config.world, o.config.link, o.p);
  Guide guide(make_encoder(link), link.copies->clone());

  auto tx = dds->writer<wire::LinkFrame>(topics::kLinkTx, topics::data_qos());
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto states = inbox.subscribe<wire::WorldState>(*dds, topics::kWorldState, topics::data_qos());
  auto adjusts = inbox.subscribe<wire::CopyAdjust>(*dds, topics::kCopyAdjust, topics::data_qos());
  auto controls = inbox.subscribe_control(*dds);
  const bool matched = node::wait_until(
      [&] { return tx.matched() >= 1 && states->matched() >= 1 && adjusts->matched() >= scouts && controls->matched() >= 1; },
      [&] {
        return "proxy " + std::to_string(tx.matched()) + "/1, env server " + std::to_string(states->matched()) +
               "/1, scouts " + std::to_string(adjusts->matched()) + "/" + std::to_string(scouts);
      },
      std::chrono::seconds(60), inbox);
  if (!matched) return inbox.closed() ? 0 : 3;
  control.write(node::ready(node::kRoleGuide));
  node::log("ready");

  std::optional<Step> last_sent;           // the frame whose adjust signals we await
  std::set<uint16_t> adjusted;             // the scouts whose signal for it has come
  std::vector<uint16_t> scout_ids;
  for (int id = 1; id <= scouts; ++id) scout_ids.push_back(static_cast<uint16_t>(id));
  node::Roll roll(scout_ids);              // whose signal a frame waits for
  node::DropLog drops;
  std::optional<wire::WorldState> pending;  // a state waiting for those signals
  Clock::time_point pending_since;
  wire::LinkFrame frame;
  Fields fields;
  long frames_sent = 0;

  // A state must come after the last frame sent: the next step, a later step of the
  // same episode (the env server moved on while frames were lost and the scouts acted
  // on erasures), or the next episode's start; with a coordinate on the grid in
  // every field.
  auto check_state = [&](const wire::WorldState& s) -> std::string {
    if (static_cast<int>(s.fields.size()) != o.config.world.field_count())
      return "fields: " + std::to_string(s.fields.size()) + " values, expected " +
             std::to_string(o.config.world.field_count());
    if (s.items_in_play > o.config.world.items)
      return "items_in_play: " + std::to_string(s.items_in_play) + ", more than the world's " +
             std::to_string(o.config.world.items);
    for (size_t i = 0; i < s.fields.size(); ++i)
      if (s.fields[i] >= o.config.world.grid)
        return "fields: [" + std::to_string(i) + "] = " + std::to_string(s.fields[i]) + ", off the grid";
    // With nothing sent yet (a fresh start, or a restart mid-run) any state will do.
    const bool next = !last_sent || (s.episode == last_sent->episode && s.step > last_sent->step) ||
                      (s.episode == last_sent->episode + 1 && s.step == 0);
    if (!next)
      return "episode/step: " + std::to_string(s.episode) + "/" + std::to_string(s.step) + " does not follow " +
             std::to_string(last_sent->episode) + "/" + std::to_string(last_sent->step);
    return "";
  };
  auto check_adjust = [&](const wire::CopyAdjust& a) -> std::string {
    if (a.scout < 1 || a.scout > scouts) return "scout: " + std::to_string(a.scout) + ", not 1 to " + std::to_string(scouts);
    if (a.copies > kMaxCopies) return "copies: " + std::to_string(a.copies) + ", at most " + std::to_string(kMaxCopies);
    if (!last_sent || !(Step{a.episode, a.step} == *last_sent))
      return "episode/step: " + std::to_string(a.episode) + "/" + std::to_string(a.step) + " is not the frame awaiting signals";
    if (adjusted.count(a.scout)) return "scout: " + std::to_string(a.scout) + " signalled this frame already";
    return "";
  };

  auto send = [&](const wire::WorldState& s) {
    fields.assign(s.fields.begin(), s.fields.end());
    if (s.step == 0) guide.begin_episode();
    const int v = guide.copies();
    pack_copies(guide.frames({fields, s.reward, s.items_in_play}), v, frame);
    frame.episode = s.episode;
    frame.step = s.step;
    frame.sender = 0;
    frame.receiver = 0;
    tx.write(frame);
    last_sent = Step{s.episode, s.step};
    adjusted.clear();
    ++frames_sent;
  };
  auto try_send = [&](bool timed_out) {
    if (!pending) return;
    // Signals still due for the last frame from scouts not known to be silent; none
    // when the env server has gone past it (those signals will never come).
    const bool follows = last_sent && ((pending->episode == last_sent->episode && pending->step == last_sent->step + 1) ||
                                       (pending->episode == last_sent->episode + 1 && pending->step == 0));
    auto signalled = [&](uint16_t id) { return adjusted.count(id) > 0; };
    if (follows && roll.waiting(signalled) && !timed_out) return;
    if (timed_out && follows)
      for (uint16_t id : roll.time_out(signalled))
        node::log("episode %u step %u: no copy-adjust signal from scout %u in %lld ms; not waiting for it until it "
                  "signals again", pending->episode, pending->step, id, static_cast<long long>(adjust_timeout.count()));
    send(*pending);
    pending.reset();
  };

  inbox.dispatch([&](node::Event& event) {
    if (auto* s = std::get_if<wire::WorldState>(&event)) {
      if (const std::string bad = check_state(*s); !bad.empty()) return drops.drop(topics::kWorldState, bad);
      pending = *s;
      pending_since = Clock::now();
    } else if (auto* a = std::get_if<wire::CopyAdjust>(&event)) {
      if (const std::string bad = check_adjust(*a); !bad.empty()) return drops.drop(topics::kCopyAdjust, bad);
      guide.on_feedback(a->scout - 1, {a->copies, a->locked});
      adjusted.insert(a->scout);
      roll.heard(a->scout);
    } else if (auto* c = std::get_if<wire::EpisodeControl>(&event)) {
      if (c->kind == static_cast<uint8_t>(wire::ControlKind::Shutdown)) inbox.close();
    } else if (auto* r = std::get_if<node::RefusedControl>(&event)) {
      return drops.drop(topics::kEpisodeControl, r->why);
    }
    try_send(false);
  });
  inbox.wait_closed(std::chrono::milliseconds(5), [&] {
    if (pending && Clock::now() - pending_since >= adjust_timeout) try_send(true);
  });
  node::log("stopped after %ld frames; dropped: %s", frames_sent, drops.summary().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-guide", kUsage.c_str()}, argc, argv, run); }
