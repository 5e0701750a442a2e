// gs-channel-proxy: the only bridge from the guide's transmit topic to each scout's
// receive topic. It corrupts every copy of every frame with the channel model, per
// receiver, with the library's counter-based noise (so the flips equal gs-eval's),
// takes channel changes from gsctl noise at the next frame, and publishes what it
// did per scout. The last change is kept in --channel-state: gsctl noise is gone by
// the time a proxy restarts, and its sample with it, so a restarted proxy reads the
// channel it ran back from that file.
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "gs/link/channel.h"
#include "gs/link/vote.h"
#include "drop_log.h"
#include "link_wire.h"
#include "node.h"

namespace {

using namespace gs;

struct PerScout {
  uint64_t frames = 0, bits = 0, flipped = 0;
};

// A channel command as the state file keeps it: one line, every field of ChannelControl.
std::string state_line(const wire::ChannelControl& c) {
  std::ostringstream s;
  s.precision(17);
  s << c.sequence << ' ' << c.model << ' ' << c.p << ' ' << c.burst << ' ' << c.depth << ' ' << c.period << ' ' << c.seed
    << '\n';
  return s.str();
}

// The command of a state file, if there is one that reads whole.
std::optional<wire::ChannelControl> read_state(const std::string& path) {
  std::ifstream in(path);
  wire::ChannelControl c;
  if (in >> c.sequence >> c.model >> c.p >> c.burst >> c.depth >> c.period >> c.seed) return c;
  return std::nullopt;
}

const std::string kUsage = std::string(
    "usage: gs-channel-proxy --config FILE [options]\n"
    "  The noisy link: takes the guide's frames and publishes each scout's copies with the\n"
    "  channel's bit flips (the same counter-based noise as gs-eval); gsctl noise changes it live.\n"
    "  Topics: reads gs/link/tx, gs/channel/control; writes gs/link/rx/<i>, gs/channel/stats.\n"
    "  Exit status: 0 on SHUTDOWN or a signal, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --stats-ms MS          how often it publishes ChannelStats (default 500)\n"
    "  --channel-state FILE   keeps the last gsctl noise command there and takes it back on start\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"stats-ms", "channel-state"}), {});
  const auto state_path = args.value("channel-state");
  const node::Options o = node::parse_options(args);
  const auto stats_every = std::chrono::milliseconds(args.integer("stats-ms", 500, 10, 600000));
  node::init_log("gs-channel-proxy");
  node::Inbox inbox;
  node::handle_termination([&] { inbox.close(); });
  auto dds = transport::open_participant(o.vendor, o.domain);
  const int scouts = o.config.world.scouts;
  const ModeLink link = link_for_mode(o.mode, o.config.world, o.config.link, o.p);
  ChannelSpec spec = o.config.channel;
  spec.p = link.p;
  std::unique_ptr<ChannelModel> channel = make_channel(spec);
  uint64_t noise_seed = o.config.seeds.noise;
  node::log("vendor %s, domain %d, config %s, mode %s, channel %s, noise seed %llu", dds->vendor(), o.domain,
            o.config.source.c_str(), mode_name(o.mode), channel->describe().c_str(),
            static_cast<unsigned long long>(noise_seed));

  std::vector<transport::Writer<wire::LinkFrame>> rx;
  for (int id = 1; id <= scouts; ++id) rx.push_back(dds->writer<wire::LinkFrame>(topics::link_rx(id), topics::data_qos()));
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto stats = dds->writer<wire::ChannelStats>(topics::kChannelStats, topics::stats_qos());
  auto tx = inbox.subscribe<wire::LinkFrame>(*dds, topics::kLinkTx, topics::data_qos());
  auto controls = inbox.subscribe_control(*dds);
  auto channel_control = inbox.subscribe<wire::ChannelControl>(*dds, topics::kChannelControl, topics::channel_control_qos());
  const bool matched = node::wait_until(
      [&] {
        for (const auto& w : rx)
          if (w.matched() < 1) return false;
        return tx->matched() >= 1 && controls->matched() >= 1;
      },
      [&] {
        std::ostringstream s;
        s << "guide " << tx->matched() << "/1, scouts";
        for (size_t i = 0; i < rx.size(); ++i) s << ' ' << i + 1 << ':' << rx[i].matched();
        return s.str();
      },
      std::chrono::seconds(60), inbox);
  if (!matched) return inbox.closed() ? 0 : 3;
  control.write(node::ready(node::kRoleProxy));
  node::log("ready");

  const int frame_bits = link.frame_bits();
  std::vector<PerScout> counts(static_cast<size_t>(scouts));
  std::vector<BitFrame> copies, noisy, erased(kMaxCopies);
  wire::LinkFrame out;
  uint32_t last_sequence = 0;
  bool have_command = false;
  bool channel_changed = false;
  uint32_t last_episode = 0, last_step = 0;
  node::DropLog drops;
  // Takes a command (from gsctl noise, or the state file); its error names the field.
  auto take = [&](const wire::ChannelControl& cc) -> std::string {
    ChannelSpec commanded;
    commanded.model = cc.model;
    commanded.p = cc.p;
    commanded.burst = cc.burst;
    commanded.depth = cc.depth;
    commanded.period = static_cast<int>(std::min<uint32_t>(cc.period, 1000000000));
    try {  // its message names the field: "burst: must be at least 1 bit, ..."
      channel = make_channel(commanded);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    have_command = true;
    last_sequence = cc.sequence;
    noise_seed = cc.seed;
    channel_changed = true;
    return "";
  };
  if (const auto kept = state_path ? read_state(*state_path) : std::nullopt) {
    if (const std::string bad = take(*kept); !bad.empty())
      node::log("%s: %s; the config's channel stays", state_path->c_str(), bad.c_str());
    else
      node::log("channel %s, noise seed %llu, from the last command (%s)", channel->describe().c_str(),
                static_cast<unsigned long long>(noise_seed), state_path->c_str());
  }
  inbox.dispatch([&](node::Event& event) {
    if (auto* f = std::get_if<wire::LinkFrame>(&event)) {
      if (const std::string bad = unpack_copies(*f, frame_bits, copies); !bad.empty())
        return drops.drop(topics::kLinkTx, bad);
      if (channel_changed) {
        node::log("channel %s in force from episode %u step %u", channel->describe().c_str(), f->episode, f->step);
        channel_changed = false;
      }
      last_episode = f->episode;
      last_step = f->step;
      const bool erasing = channel->erases();  // the scouts are told which bits were lost
      for (int id = 1; id <= scouts; ++id) {
        noisy.assign(copies.begin(), copies.begin() + f->copies);  // reuses its storage frame after frame
        PerScout& n = counts[static_cast<size_t>(id - 1)];
        for (int c = 0; c < f->copies; ++c)
          n.flipped += static_cast<uint64_t>(channel->apply(
              {noise_seed, f->episode, f->step, static_cast<uint32_t>(id), static_cast<uint32_t>(c)},
              noisy[static_cast<size_t>(c)], erasing ? &erased[static_cast<size_t>(c)] : nullptr));
        ++n.frames;
        n.bits += static_cast<uint64_t>(f->copies) * static_cast<uint64_t>(f->bit_length);
        pack_copies(noisy.data(), f->copies, out, erasing ? erased.data() : nullptr);
        out.episode = f->episode;
        out.step = f->step;
        out.sender = f->sender;
        out.receiver = static_cast<uint16_t>(id);
        rx[static_cast<size_t>(id - 1)].write(out);
      }
    } else if (auto* cc = std::get_if<wire::ChannelControl>(&event)) {
      if (have_command && cc->sequence == last_sequence) return;  // the same command again
      if (const std::string bad = take(*cc); !bad.empty()) return drops.drop(topics::kChannelControl, bad);
      if (state_path) write_file_atomic(*state_path, state_line(*cc));
      node::log("channel control %u: %s, noise seed %llu, after episode %u step %u", cc->sequence,
                channel->describe().c_str(), static_cast<unsigned long long>(noise_seed), last_episode, last_step);
    } else if (auto* c = std::get_if<wire::EpisodeControl>(&event)) {
      if (c->kind == static_cast<uint8_t>(wire::ControlKind::Shutdown)) inbox.close();
    } else if (auto* r = std::get_if<node::RefusedControl>(&event)) {
      drops.drop(topics::kEpisodeControl, r->why);
    }
  });
  inbox.wait_closed(stats_every, [&] {
    for (int id = 1; id <= scouts; ++id) {
      const PerScout& n = counts[static_cast<size_t>(id - 1)];
      stats.write({static_cast<uint16_t>(id), n.frames, n.bits, n.flipped, channel->describe()});
    }
  });
  node::log("dropped: %s", drops.summary().c_str());
  for (int id = 1; id <= scouts; ++id) {
    const PerScout& n = counts[static_cast<size_t>(id - 1)];
    node::log("scout %d: %llu frames, %llu of %llu bits flipped", id, static_cast<unsigned long long>(n.frames),
              static_cast<unsigned long long>(n.flipped), static_cast<unsigned long long>(n.bits));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-channel-proxy", kUsage.c_str()}, argc, argv, run); }
