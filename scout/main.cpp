// gs-scout --id N: one scout as a process. Its only inputs are the frames on its
// receive topic (what crossed the channel), episode start/end, and its own
// actions: it holds a gs::Scout, which cannot see the world by construction.
#include <deque>
#include <optional>

#include "cli/main_guard.h"
#include "gs/scout/scout.h"
#include "drop_log.h"
#include "link_wire.h"
#include "node.h"

namespace {

using namespace gs;

std::unique_ptr<Policy> make_policy(const node::Options& o, int index, const std::string& model_dir) {
  if (o.mode == EvalMode::Random) return std::make_unique<RandomPolicy>(o.seed, index);
  // The same network as gs-eval's scout `index`, loaded from the same file.
  const std::string path = scout_model_path(model_dir, index);
  auto net = std::make_shared<const QNetwork>(QNetwork::from_tensors(read_tensor_file(path), path));
  return std::make_unique<GreedyPolicy>(net, true, o.seed, index);
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"id", "stats-ms", "erasure-ms"}), {});
  const node::Options o = node::parse_options(args);
  const int scouts = o.config.world.scouts;
  const int id = static_cast<int>(args.integer("id", 0, 1, scouts));
  if (!args.value("id")) throw cli::UsageError("--id is required (1 to " + std::to_string(scouts) + ")");
  const auto stats_every = std::chrono::milliseconds(args.integer("stats-ms", 500, 10, 600000));
  // A frame this late is taken as lost (the link is down): act on the recoverer. Less
  // than the env server's step timeout (2 s), more than the guide's wait for a dead
  // scout's signal (1 s), so a healthy link never gets here.
  const auto erasure_after = std::chrono::milliseconds(args.integer("erasure-ms", 1500, 1, 600000));
  const int index = id - 1;
  node::init_log("gs-scout-" + std::to_string(id));
  node::Inbox inbox;
  node::handle_termination([&] { inbox.close(); });
  auto dds = transport::open_participant(o.vendor, o.domain);
  node::log("vendor %s, domain %d, config %s, mode %s, model %s", dds->vendor(), o.domain, o.config.source.c_str(),
            mode_name(o.mode), o.config.model_dir.c_str());

  ModeLink link = link_for_mode(o.mode, o.config.world, o.config.link, o.p);
  Scout scout(o.config.world, index, link.scout, link.copies->clone(), make_policy(o, index, o.config.model_dir));

  auto actions = dds->writer<wire::ScoutAction>(topics::kScoutAction, topics::data_qos());
  auto adjusts = dds->writer<wire::CopyAdjust>(topics::kCopyAdjust, topics::data_qos());
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto stats = dds->writer<wire::ScoutStats>(topics::kScoutStats, topics::stats_qos());
  auto frames = inbox.subscribe<wire::LinkFrame>(*dds, topics::link_rx(id), topics::data_qos());
  auto controls = inbox.subscribe<wire::EpisodeControl>(*dds, topics::kEpisodeControl, topics::control_qos());
  const bool matched = node::wait_until(
      [&] { return actions.matched() >= 1 && adjusts.matched() >= 1 && frames->matched() >= 1 && controls->matched() >= 1; },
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
  std::vector<BitFrame> copies;
  node::DropLog drops;
  const std::string rx_topic = topics::link_rx(id);
  std::optional<uint32_t> next_step;    // the step whose frame is due in the running episode
  std::optional<uint32_t> last_framed;  // the last step acted on with its frame
  auto due_since = std::chrono::steady_clock::now();
  bool erasing = false;
  auto send = [&](uint32_t ep, uint32_t step, Action a) {
    adjusts.write({ep, step, static_cast<uint16_t>(id), scout.last_passed(),
                   static_cast<uint8_t>(scout.feedback().copies)});
    actions.write({ep, step, static_cast<uint16_t>(id), static_cast<uint8_t>(action_index(a))});
    next_step = step + 1;
    due_since = std::chrono::steady_clock::now();
  };
  auto act_on = [&](const wire::LinkFrame& f) {
    if (const std::string bad = unpack_copies(f, link.scout.layout.frame_bits(), copies); !bad.empty())
      return drops.drop(rx_topic, bad);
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
    send(f.episode, f.step, scout.act(copies.data(), f.copies));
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
        if (const std::string bad = unpack_copies(*f, link.scout.layout.frame_bits(), copies); !bad.empty())
          return drops.drop(rx_topic, bad);
        const bool next = last_started ? f->episode == *last_started + 1 : true;
        if (!next || early.size() >= 64)
          return drops.drop(rx_topic, "episode: " + std::to_string(f->episode) + " is not running nor next");
        early.push_back(*f);
        return;
      }
      act_on(*f);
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
    }
  });
  auto last_stats = std::chrono::steady_clock::now();
  inbox.wait_closed(std::chrono::milliseconds(10), [&] {
    const auto now = std::chrono::steady_clock::now();
    if (episode && next_step && now - due_since >= erasure_after) {
      if (!erasing)
        node::log("no frame for episode %u step %u in %lld ms: acting on erasures", *episode, *next_step,
                  static_cast<long long>(erasure_after.count()));
      erasing = true;
      send(*episode, *next_step, scout.act_on_erasure());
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

int main(int argc, char** argv) { return gs::cli::main_guard("gs-scout", argc, argv, run); }
