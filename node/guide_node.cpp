#include "guide_node.h"

#include "gs/link/vote.h"
#include "link_wire.h"
#include "roles.h"

namespace gs::node {

namespace {

// The mode's copy policy, at the V the memory kept (a restarted guide), else its start.
std::unique_ptr<CopyPolicy> kept_copies(const ModeLink& link, std::optional<int> kept) {
  std::unique_ptr<CopyPolicy> copies = link.copies->clone();
  if (kept) copies->on_adjust(*kept);
  return copies;
}

// The kept V, if any; an unreadable one is said (into `why`) and taken as none.
std::optional<int> read_kept(CopiesMemory* memory, std::string& why) {
  try {
    return memory ? memory->read() : std::nullopt;
  } catch (const std::runtime_error& e) {
    why = e.what();
    return std::nullopt;
  }
}

}  // namespace

GuideNode::GuideNode(const GuideSettings& settings, CopiesMemory* memory)
    : s_(settings),
      memory_(memory),
      taken_back_(read_kept(memory, unreadable_)),
      link_(link_for_mode(s_.mode, s_.world, s_.link, s_.p)),
      guide_(make_encoder(link_), kept_copies(link_, taken_back_)),
      // Whose signals a frame waits for: none where the scouts send none (mode_feedback).
      roll_(mode_feedback(s_.mode) ? Roll::of_scouts(s_.world.scouts) : Roll({})) {
  ports_.in = {{topics::kWorldState, transport::WireType::WorldState, topics::data_qos(), 1, "env server"},
               {topics::kCopyAdjust, transport::WireType::CopyAdjust, topics::data_qos(), s_.world.scouts, "scouts"},
               {topics::kRunControl, transport::WireType::EpisodeControl, topics::control_qos(), 1, "env server"}};
  ports_.out = {{topics::kLinkTx, transport::WireType::LinkFrame, topics::data_qos(), 1, "proxy"},
                {topics::kEpisodeControl, transport::WireType::EpisodeControl, topics::control_qos(), 0, ""}};
}

void GuideNode::start(Context& cx) {
  cx.write(kControlOut, ready(kRoleGuide));
  if (taken_back_) cx.log("the team's V taken back from the kept state: %d", *taken_back_);
  if (!unreadable_.empty()) cx.log("the kept state: %s; the team's V starts as the mode's", unreadable_.c_str());
  cx.log("ready");
}

// A state must come after the latest one taken (the one waiting to go, else the
// last frame sent): the next step, a later step of the same episode (the env server
// moved on while frames were lost and the scouts acted on erasures), or an episode's
// start; with a coordinate on the grid in every field. A newer state replaces one
// still waiting: the env server has gone past that step.
std::string GuideNode::check_state(const wire::WorldState& s) const {
  const WorldSpec& w = s_.world;
  if (static_cast<int>(s.fields.size()) != w.field_count())
    return "fields: " + std::to_string(s.fields.size()) + " values, expected " + std::to_string(w.field_count());
  if (s.items_in_play > w.items)
    return "items_in_play: " + std::to_string(s.items_in_play) + ", more than the world's " + std::to_string(w.items);
  for (size_t i = 0; i < s.fields.size(); ++i)
    if (s.fields[i] >= w.grid) return "fields: [" + std::to_string(i) + "] = " + std::to_string(s.fields[i]) + ", off the grid";
  if (s.ending > static_cast<uint8_t>(wire::Ending::Capped))
    return "ending: " + std::to_string(s.ending) + ", not 0 (running), 1 (done) or 2 (capped)";
  const std::optional<Step> latest = pending_ ? std::optional<Step>(Step{pending_->episode, pending_->step}) : last_sent_;
  // With nothing taken yet (a fresh start, or a restart mid-run) any state will do.
  // Step 0 of the episode in progress again is an env server restarted on its journal,
  // replaying the episode it lost: refused, its scouts would play it blind.
  const bool next = !latest || (s.episode == latest->episode && s.step > latest->step) ||
                    (s.step == 0 && (s.episode == latest->episode + 1 ||
                                     (s.episode == latest->episode && latest->step > 0)));
  if (!next)
    return "episode/step: " + std::to_string(s.episode) + "/" + std::to_string(s.step) + " does not follow " +
           std::to_string(latest->episode) + "/" + std::to_string(latest->step);
  return "";
}

std::string GuideNode::check_adjust(const wire::CopyAdjust& a) const {
  const int scouts = s_.world.scouts;
  if (a.scout < 1 || a.scout > scouts) return "scout: " + std::to_string(a.scout) + ", not 1 to " + std::to_string(scouts);
  if (a.copies > kMaxCopies) return "copies: " + std::to_string(a.copies) + ", at most " + std::to_string(kMaxCopies);
  if (!last_sent_ || !(Step{a.episode, a.step} == *last_sent_))
    return "episode/step: " + std::to_string(a.episode) + "/" + std::to_string(a.step) + " is not the frame awaiting signals";
  if (adjusted_.count(a.scout)) return "scout: " + std::to_string(a.scout) + " signalled this frame already";
  return "";
}

void GuideNode::on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) {
  if (port == kStates) {
    const auto& s = sample.as<wire::WorldState>();
    if (const std::string bad = check_state(s); !bad.empty()) return drops_.drop(cx, topics::kWorldState, bad);
    pending_ = s;
    pending_since_ = cx.now();
  } else if (port == kAdjusts) {
    const auto& a = sample.as<wire::CopyAdjust>();
    if (const std::string bad = check_adjust(a); !bad.empty()) return drops_.drop(cx, topics::kCopyAdjust, bad);
    guide_.on_feedback(a.scout - 1, {a.copies, a.locked});
    if (a.copies != 0 && memory_) memory_->keep(a.copies);
    adjusted_.insert(a.scout);
    roll_.heard(a.scout);
  } else if (port == kControl) {
    const auto& c = sample.as<wire::EpisodeControl>();
    if (std::string why = gate_.admit(c, from); !why.empty()) return drops_.drop(cx, topics::kRunControl, why);
    if (c.kind == static_cast<uint8_t>(wire::ControlKind::Shutdown)) return cx.finish(0);
  }
  try_send(false, cx);
}

bool GuideNode::follows_last(const wire::WorldState& s) const {
  return last_sent_ && ((s.episode == last_sent_->episode && s.step == last_sent_->step + 1) ||
                        (s.episode == last_sent_->episode + 1 && s.step == 0));
}

// Signals still due for the last frame from scouts not known to be silent; none
// when the env server has gone past it (those signals will never come).
void GuideNode::try_send(bool timed_out, Context& cx) {
  if (!pending_) return;
  const bool follows = follows_last(*pending_);
  auto signalled = [&](uint16_t id) { return adjusted_.count(id) > 0; };
  if (follows && roll_.waiting(signalled) && !timed_out) return;
  if (timed_out && follows)
    for (uint16_t id : roll_.time_out(signalled))
      cx.log("episode %u step %u: no copy-adjust signal from scout %u in %lld ms; not waiting for it until it "
             "signals again", pending_->episode, pending_->step, id,
             static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(s_.adjust_timeout).count()));
  send(*pending_, cx);
  pending_.reset();
}

void GuideNode::send(const wire::WorldState& s, Context& cx) {
  fields_.assign(s.fields.begin(), s.fields.end());
  if (s.step == 0) guide_.begin_episode();
  pack_copies(guide_.frames({fields_, s.reward, s.items_in_play}), guide_.copies(), frame_);
  frame_.episode = s.episode;
  frame_.step = s.step;
  frame_.ending = s.ending;
  frame_.sender = 0;
  frame_.receiver = 0;
  cx.write(kTx, frame_);
  last_sent_ = Step{s.episode, s.step};
  adjusted_.clear();
  ++frames_sent_;
}

std::optional<Time> GuideNode::next_timer() const {
  if (!pending_) return std::nullopt;
  return pending_since_ + s_.adjust_timeout;
}

void GuideNode::on_timer(Context& cx) {
  if (pending_ && cx.now() >= pending_since_ + s_.adjust_timeout) try_send(true, cx);
}

void GuideNode::stop(Context& cx) { cx.log("stopped after %ld frames; dropped: %s", frames_sent_, drops_.summary().c_str()); }

}  // namespace gs::node
