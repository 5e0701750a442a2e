#include "proxy_node.h"

#include "gs/link/vote.h"
#include "link_wire.h"
#include "roles.h"

namespace gs::node {

ProxyNode::ProxyNode(const ProxySettings& settings, ChannelMemory* memory)
    : s_(settings),
      memory_(memory),
      frame_bits_(link_for_mode(s_.mode, s_.world, s_.link, s_.channel.p).frame_bits()),
      channel_(make_channel(s_.channel)),
      noise_seed_(s_.noise_seed),
      counts_(static_cast<size_t>(s_.world.scouts)),
      erased_(kMaxCopies) {
  ports_.in = {{topics::kLinkTx, transport::WireType::LinkFrame, topics::data_qos(), 1, "guide"},
               {topics::kRunControl, transport::WireType::EpisodeControl, topics::control_qos(), 1, "env server"},
               {topics::kChannelControl, transport::WireType::ChannelControl, topics::channel_control_qos(), 0, "", true}};
  for (int id = 1; id <= s_.world.scouts; ++id)
    ports_.out.push_back({topics::link_rx(id), transport::WireType::LinkFrame, topics::data_qos(), 1,
                          "scout " + std::to_string(id)});
  ports_.out.push_back({topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), 0, ""});
  ports_.out.push_back({topics::kChannelStats, transport::WireType::ChannelStats, topics::stats_qos(), 0, ""});
}

void ProxyNode::start(Context& cx) {
  cx.log("channel %s, noise seed %llu", channel_->describe().c_str(), static_cast<unsigned long long>(noise_seed_));
  take_back_kept(cx);
  cx.write(control_port(), ready(kRoleProxy));
  cx.log("ready");
  next_stats_ = cx.now() + s_.stats_every;
}

// A restarted proxy goes on with the last command, kept in memory_; one it cannot
// read or take is said, and the config's channel stays.
void ProxyNode::take_back_kept(Context& cx) {
  std::optional<wire::ChannelControl> kept;
  std::string bad;
  try {
    kept = memory_ ? memory_->read() : std::nullopt;
  } catch (const std::runtime_error& e) {
    bad = e.what();
  }
  if (kept) bad = take(*kept);
  if (!bad.empty())
    cx.log("the kept channel command: %s; the config's channel stays", bad.c_str());
  else if (kept)
    cx.log("channel %s, noise seed %llu, from the last command kept", channel_->describe().c_str(),
           static_cast<unsigned long long>(noise_seed_));
}

// Takes a command; its error names the field ("burst: must be at least 1 bit, ...").
std::string ProxyNode::take(const wire::ChannelControl& cc) {
  ChannelSpec commanded;
  commanded.model = cc.model;
  commanded.p = cc.p;
  commanded.burst = cc.burst;
  commanded.depth = cc.depth;
  commanded.period = static_cast<int>(std::min<uint32_t>(cc.period, 1000000000));
  try {
    channel_ = make_channel(commanded);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  last_sequence_ = cc.sequence;
  noise_seed_ = cc.seed;
  channel_changed_ = true;
  return "";
}

void ProxyNode::on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) {
  if (port == kTx) return forward(sample.as<wire::LinkFrame>(), cx);
  if (port == kChannelControl) return on_command(sample.as<wire::ChannelControl>(), cx);
  const auto& c = sample.as<wire::EpisodeControl>();
  if (std::string why = gate_.admit(c, from); !why.empty()) return drops_.drop(cx, topics::kRunControl, why);
  if (c.kind == static_cast<uint8_t>(wire::ControlKind::Shutdown)) cx.finish(0);
}

void ProxyNode::on_command(const wire::ChannelControl& cc, Context& cx) {
  if (last_sequence_ && cc.sequence == *last_sequence_) return;  // the same command again
  if (const std::string bad = take(cc); !bad.empty()) return drops_.drop(cx, topics::kChannelControl, bad);
  if (memory_) memory_->keep(cc);
  cx.log("channel control %u: %s, noise seed %llu, after episode %u step %u", cc.sequence,
         channel_->describe().c_str(), static_cast<unsigned long long>(noise_seed_), last_episode_, last_step_);
}

void ProxyNode::forward(const wire::LinkFrame& f, Context& cx) {
  if (const std::string bad = unpack_copies(f, frame_bits_, copies_); !bad.empty())
    return drops_.drop(cx, topics::kLinkTx, bad);
  if (channel_changed_) {
    cx.log("channel %s in force from episode %u step %u", channel_->describe().c_str(), f.episode, f.step);
    channel_changed_ = false;
  }
  last_episode_ = f.episode;
  last_step_ = f.step;
  const bool erasing = channel_->erases();  // the scouts are told which bits were lost
  for (int id = 1; id <= s_.world.scouts; ++id) {
    noisy_.assign(copies_.begin(), copies_.begin() + f.copies);  // reuses its storage frame after frame
    PerScout& n = counts_[static_cast<size_t>(id - 1)];
    for (int c = 0; c < f.copies; ++c)
      n.flipped += static_cast<uint64_t>(channel_->apply(
          {noise_seed_, f.episode, f.step, static_cast<uint32_t>(id), static_cast<uint32_t>(c)},
          noisy_[static_cast<size_t>(c)], erasing ? &erased_[static_cast<size_t>(c)] : nullptr));
    ++n.frames;
    n.bits += static_cast<uint64_t>(f.copies) * static_cast<uint64_t>(f.bit_length);
    pack_copies(noisy_.data(), f.copies, out_, erasing ? erased_.data() : nullptr);
    out_.episode = f.episode;
    out_.step = f.step;
    out_.ending = f.ending;
    out_.sender = f.sender;
    out_.receiver = static_cast<uint16_t>(id);
    cx.write(id - 1, out_);
  }
}

void ProxyNode::publish_stats(Context& cx) {
  for (int id = 1; id <= s_.world.scouts; ++id) {
    const PerScout& n = counts_[static_cast<size_t>(id - 1)];
    cx.write(stats_port(), wire::ChannelStats{static_cast<uint16_t>(id), n.frames, n.bits, n.flipped, channel_->describe()});
  }
}

void ProxyNode::on_timer(Context& cx) {
  publish_stats(cx);
  next_stats_ = cx.now() + s_.stats_every;
}

void ProxyNode::stop(Context& cx) {
  cx.log("dropped: %s", drops_.summary().c_str());
  for (int id = 1; id <= s_.world.scouts; ++id) {
    const PerScout& n = counts_[static_cast<size_t>(id - 1)];
    cx.log("scout %d: %llu frames, %llu of %llu bits flipped", id, static_cast<unsigned long long>(n.frames),
           static_cast<unsigned long long>(n.flipped), static_cast<unsigned long long>(n.bits));
  }
}

}  // namespace gs::node
