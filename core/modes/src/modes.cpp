#include "gs/sim/modes.h"

#include "gs/belief/belief_receiver.h"
#include "gs/scout/coded_receiver.h"

namespace gs {

const char* mode_name(EvalMode m) {
  switch (m) {
    case EvalMode::Norm: return "norm";
    case EvalMode::Noised: return "noised";
    case EvalMode::Crc: return "crc";
    case EvalMode::Checksum: return "checksum";
    case EvalMode::Random: return "random";
    case EvalMode::Belief: return "belief";
    case EvalMode::Coded: return "coded";
  }
  return "?";
}

const std::vector<EvalMode>& all_modes() {
  static const std::vector<EvalMode> modes = {EvalMode::Norm,   EvalMode::Noised, EvalMode::Crc,  EvalMode::Checksum,
                                              EvalMode::Random, EvalMode::Belief, EvalMode::Coded};
  return modes;
}

std::string mode_names() {
  std::string out;
  for (EvalMode m : all_modes()) out += (out.empty() ? "" : ", ") + std::string(mode_name(m));
  return out;
}

bool parse_mode(const std::string& name, EvalMode& out) {
  for (EvalMode m : all_modes())
    if (name == mode_name(m)) {
      out = m;
      return true;
    }
  return false;
}

bool mode_needs_model(EvalMode m) { return m != EvalMode::Random; }

bool mode_locks(EvalMode m) { return m == EvalMode::Belief; }

bool mode_feedback(EvalMode m) { return m != EvalMode::Norm && m != EvalMode::Noised; }

double mode_p(EvalMode m, double channel_p) { return m == EvalMode::Norm ? 0.0 : channel_p; }

EvalMode channel_handling_mode(ChannelHandling handling) {
  return handling == ChannelHandling::None ? EvalMode::Noised : EvalMode::Crc;
}

EvalMode train_mode(const TrainSpec& train) {
  return train.channel.enabled ? channel_handling_mode(train.channel.handling) : EvalMode::Norm;
}

ModeLink link_for_mode(EvalMode mode, const WorldSpec& world, const LinkSpec& link, double p) {
  ModeLink out;
  p = mode_p(mode, p);
  const RecovererParams recoverer{link.recoverer.history, link.recoverer.valid_weight};
  auto handled = [&](Check check) {
    out.scout = ScoutLink{FrameLayout{world.field_count(), check}, link.recoverer.enabled, recoverer};
    out.copies = make_copy_policy(link);
  };
  auto unhandled = [&] {
    out.scout = ScoutLink{FrameLayout{world.field_count(), Check::None}, false, recoverer};
    out.copies = std::make_unique<FixedCopies>(1);
  };
  switch (mode) {
    case EvalMode::Norm: unhandled(); break;
    case EvalMode::Noised: unhandled(); break;
    case EvalMode::Crc: handled(Check::Crc8); break;
    case EvalMode::Checksum: handled(Check::SumComplement); break;
    case EvalMode::Random: handled(link.check); break;
    case EvalMode::Coded:  // the paper's adaptive V, counting blocks of the coded frame
      handled(Check::Crc8);
      out.coded = std::make_unique<CodedLink>(CompactLayout::of(world), paper_frame_bits(world),
                                              link.adaptive_params.cap, link.coded.interleave);
      break;
    case EvalMode::Belief: {
      const CodedSpec& c = link.coded;
      out.scout = ScoutLink{FrameLayout{world.field_count(), Check::None}, false, recoverer};
      const int block = paper_frame_bits(world);
      out.coded = std::make_unique<CodedLink>(CompactLayout::of(world), block, c.cap, c.interleave);
      if (c.tracking_frames)
        out.tracking = std::make_unique<CodedLink>(CompactLayout::tracking(world), block, c.cap, c.interleave);
      AdaptiveCopiesParams tracking;
      tracking.start = tracking.cap = c.cap;
      tracking.step = 1;
      tracking.lower_at = c.adapt ? 0.1 : 0;
      tracking.window = c.window;
      tracking.floor = c.floor;
      out.copies = std::make_unique<LockedCopies>(world.scouts, tracking);
      break;
    }
  }
  out.p = p;
  return out;
}

std::unique_ptr<FrameEncoder> make_encoder(const ModeLink& link) {
  if (link.coded) return std::make_unique<CodedEncoder>(*link.coded, link.tracking.get());
  return std::make_unique<PaperEncoder>(link.scout.layout);
}

std::unique_ptr<Receiver> make_receiver(EvalMode mode, const ModeLink& link, const WorldSpec& world,
                                        const LinkSpec& spec, int index,
                                        const std::vector<std::shared_ptr<const QNetwork>>& nets,
                                        const EscapeRule& escape) {
  if (mode == EvalMode::Belief) {
    BeliefParams params;
    params.beam = spec.coded.beam;
    params.deviation = spec.coded.deviation;
    params.peer_escape = escape;
    return std::make_unique<BeliefReceiver>(world, index, *link.coded, link.tracking.get(), nets, params);
  }
  if (mode == EvalMode::Coded)
    return std::make_unique<CodedReceiver>(world, index, *link.coded,
                                           RecovererParams{spec.recoverer.history, spec.recoverer.valid_weight});
  return std::make_unique<VotingReceiver>(world, index, link.scout);
}

}  // namespace gs
