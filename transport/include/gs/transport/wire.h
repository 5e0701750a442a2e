#pragma once
// The wire types as plain C++ structs: what the processes read and write. Each
// mirrors one struct of idl/guidescout.idl field for field, and says so once, in its
// table() (name, member, bound per field), which everything else walks: both vendor
// backends' conversions, the recorder's JSON and its schemas, and the test that reads
// the IDL and compares (tests/integration/wire_idl_test.cpp). GS_WIRE_TYPES, at the end,
// lists the types; gs/transport/wire_types.h derives the rest from it (WireType,
// wire::Sample, with_wire_type). docs/PROTOCOL.md, "Adding a wire type".
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace gs::wire {

// Bounds the IDL puts on sequences and strings; the seam rejects a sample past them.
constexpr size_t kMaxFrameBytes = 8192;
constexpr size_t kMaxFields = 64;
constexpr size_t kMaxModelName = 16;
constexpr size_t kMaxModelDescription = 64;

// One field of wire struct S: its IDL name, its member, the IDL's bound (sequences and
// strings; 0 for the rest), and `named`, which finds the field of the same name in
// another struct: a data member (idlc's C structs) or an accessor (fastddsgen's
// classes), `named(v)` giving a reference to it (or its value, from a const object of
// a class with accessors).
template <class S, class M, class Named> struct Field {
  using type = M;
  const char* name;
  M S::*member;
  Named named;
  size_t bound;
};
template <class S, class M, class Named>
constexpr Field<S, M, Named> field(const char* name, M S::*member, Named named, size_t bound = 0) {
  return {name, member, named, bound};
}

// The same-named field of any struct (see Field::named).
#define GS_WIRE_NAMED(name)                                                                          \
  [](auto& gs_wire_v) -> decltype(auto) {                                                            \
    auto gs_wire_call = [](auto& gs_wire_x) -> decltype(gs_wire_x.name()) { return gs_wire_x.name(); }; \
    if constexpr (std::is_invocable_v<decltype(gs_wire_call), decltype(gs_wire_v)>)                  \
      return gs_wire_call(gs_wire_v);                                                                \
    else                                                                                             \
      return (gs_wire_v.name);                                                                       \
  }
// An entry of S::table(): a scalar field, and a sequence or string with its bound.
#define GS_WIRE_FIELD(S, name) ::gs::wire::field(#name, &S::name, GS_WIRE_NAMED(name))
#define GS_WIRE_BOUNDED(S, name, bound) ::gs::wire::field(#name, &S::name, GS_WIRE_NAMED(name), bound)

struct LinkFrame {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t sender = 0;
  uint16_t receiver = 0;
  uint8_t copies = 0;
  uint16_t bit_length = 0;
  std::vector<uint8_t> bits;  // copies * bit_length bits, MSB first, at most 8192 bytes
  std::vector<uint8_t> erased;  // empty, or as `bits`: 1 marks a bit the channel erased
  uint8_t ending = 0;  // Ending: training's last frame of an episode says how it ended

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(LinkFrame, episode), GS_WIRE_FIELD(LinkFrame, step),
                           GS_WIRE_FIELD(LinkFrame, sender), GS_WIRE_FIELD(LinkFrame, receiver),
                           GS_WIRE_FIELD(LinkFrame, copies), GS_WIRE_FIELD(LinkFrame, bit_length),
                           GS_WIRE_BOUNDED(LinkFrame, bits, kMaxFrameBytes),
                           GS_WIRE_BOUNDED(LinkFrame, erased, kMaxFrameBytes), GS_WIRE_FIELD(LinkFrame, ending));
  }
};

struct WorldState {
  uint32_t episode = 0;
  uint32_t step = 0;
  int32_t reward = 0;
  uint8_t items_in_play = 0;
  std::vector<uint8_t> fields;  // at most 64
  uint8_t ending = 0;           // Ending

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(WorldState, episode), GS_WIRE_FIELD(WorldState, step),
                           GS_WIRE_FIELD(WorldState, reward), GS_WIRE_FIELD(WorldState, items_in_play),
                           GS_WIRE_BOUNDED(WorldState, fields, kMaxFields), GS_WIRE_FIELD(WorldState, ending));
  }
};

struct ScoutAction {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t scout = 0;
  uint8_t action = 0;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(ScoutAction, episode), GS_WIRE_FIELD(ScoutAction, step),
                           GS_WIRE_FIELD(ScoutAction, scout), GS_WIRE_FIELD(ScoutAction, action));
  }
};

struct CopyAdjust {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t scout = 0;
  bool check_passed = false;
  uint8_t copies = 0;
  bool locked = true;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(CopyAdjust, episode), GS_WIRE_FIELD(CopyAdjust, step),
                           GS_WIRE_FIELD(CopyAdjust, scout), GS_WIRE_FIELD(CopyAdjust, check_passed),
                           GS_WIRE_FIELD(CopyAdjust, copies), GS_WIRE_FIELD(CopyAdjust, locked));
  }
};

// NEXT is an END of `episode` and the START of `episode + 1` in one sample (its epsilon
// is the new episode's): between two episodes the env server sends one sample to every
// process, not two.
enum class ControlKind : uint8_t { Ready = 0, Start = 1, End = 2, Shutdown = 3, Next = 4 };

// How a training episode's last state (its terminal frame) came: a learner stores the
// transition into it as terminal (Done) or not (Capped: the episode was cut). Every
// other state and frame, and every one of an evaluation, goes on (Running).
enum class Ending : uint8_t { Running = 0, Done = 1, Capped = 2 };

struct EpisodeControl {
  uint8_t kind = 0;  // ControlKind
  uint16_t sender = 0;
  uint32_t episode = 0;
  uint64_t seed = 0;
  uint32_t steps = 0;
  bool capped = false;
  int64_t team_return = 0;
  uint32_t missed_actions = 0;
  double epsilon = 0;  // START (NEXT) of a training run: the (next) episode's ε

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(EpisodeControl, kind), GS_WIRE_FIELD(EpisodeControl, sender),
                           GS_WIRE_FIELD(EpisodeControl, episode), GS_WIRE_FIELD(EpisodeControl, seed),
                           GS_WIRE_FIELD(EpisodeControl, steps), GS_WIRE_FIELD(EpisodeControl, capped),
                           GS_WIRE_FIELD(EpisodeControl, team_return), GS_WIRE_FIELD(EpisodeControl, missed_actions),
                           GS_WIRE_FIELD(EpisodeControl, epsilon));
  }
};

// END or NEXT: the sample ends `episode` (steps, capped, team_return and
// missed_actions are that episode's).
inline bool ends_episode(const EpisodeControl& c) {
  return c.kind == static_cast<uint8_t>(ControlKind::End) || c.kind == static_cast<uint8_t>(ControlKind::Next);
}

// The START a NEXT carries: of `episode + 1`, with its epsilon and the seed.
inline EpisodeControl start_in(const EpisodeControl& next) {
  EpisodeControl start = next;
  start.kind = static_cast<uint8_t>(ControlKind::Start);
  start.episode = next.episode + 1;
  return start;
}

struct ChannelControl {
  uint32_t sequence = 0;  // the IDL's `_sequence` (`sequence` is an IDL keyword)
  std::string model;  // at most 16 characters
  double p = 0;
  double burst = 32;
  double depth = 0.1;
  uint32_t period = 64;
  uint64_t seed = 0;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(ChannelControl, sequence), GS_WIRE_BOUNDED(ChannelControl, model, kMaxModelName),
                           GS_WIRE_FIELD(ChannelControl, p), GS_WIRE_FIELD(ChannelControl, burst),
                           GS_WIRE_FIELD(ChannelControl, depth), GS_WIRE_FIELD(ChannelControl, period),
                           GS_WIRE_FIELD(ChannelControl, seed));
  }
};

struct ChannelStats {
  uint16_t scout = 0;
  uint64_t frames = 0;
  uint64_t bits = 0;
  uint64_t flipped = 0;
  std::string model;  // at most 64 characters

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(ChannelStats, scout), GS_WIRE_FIELD(ChannelStats, frames),
                           GS_WIRE_FIELD(ChannelStats, bits), GS_WIRE_FIELD(ChannelStats, flipped),
                           GS_WIRE_BOUNDED(ChannelStats, model, kMaxModelDescription));
  }
};

struct ScoutStats {
  uint16_t scout = 0;
  uint64_t frames = 0;
  uint64_t check_failures = 0;
  uint8_t copies = 0;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(ScoutStats, scout), GS_WIRE_FIELD(ScoutStats, frames),
                           GS_WIRE_FIELD(ScoutStats, check_failures), GS_WIRE_FIELD(ScoutStats, copies));
  }
};

// What a scout made of one step's frame, for a live view (gs-view): the fields it
// acted on (decoded, recovered or believed: only what crossed the link), its check,
// lock, V and action. Sent for the steps of viewed episodes only.
struct ScoutView {
  uint16_t scout = 0;
  uint32_t episode = 0;
  uint32_t step = 0;
  std::vector<uint8_t> fields;  // at most 64; empty while it holds still (belief, unlocked)
  bool check_passed = false;
  bool locked = true;
  uint8_t copies = 0;
  uint8_t action = 0;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(ScoutView, scout), GS_WIRE_FIELD(ScoutView, episode),
                           GS_WIRE_FIELD(ScoutView, step), GS_WIRE_BOUNDED(ScoutView, fields, kMaxFields),
                           GS_WIRE_FIELD(ScoutView, check_passed), GS_WIRE_FIELD(ScoutView, locked),
                           GS_WIRE_FIELD(ScoutView, copies), GS_WIRE_FIELD(ScoutView, action));
  }
};

// The run's progress, from the env server every 500 ms: episodes and steps so far,
// the mean steps per episode, and the rate.
struct RunStats {
  uint64_t episodes = 0;
  uint64_t total_episodes = 0;
  uint64_t steps = 0;
  double mean_steps = 0;
  double steps_per_second = 0;

  static constexpr auto table() {
    return std::make_tuple(GS_WIRE_FIELD(RunStats, episodes), GS_WIRE_FIELD(RunStats, total_episodes),
                           GS_WIRE_FIELD(RunStats, steps), GS_WIRE_FIELD(RunStats, mean_steps),
                           GS_WIRE_FIELD(RunStats, steps_per_second));
  }
};

}  // namespace gs::wire

// Every wire type, by its name in gs::wire and in the IDL's module gs::idl, in the
// order of transport::WireType and of wire::Sample's alternatives (a new one goes at
// the end). One line here, the struct above and the IDL's are all a new type needs.
#define GS_WIRE_TYPES(X) \
  X(LinkFrame)           \
  X(WorldState)          \
  X(ScoutAction)         \
  X(CopyAdjust)          \
  X(EpisodeControl)      \
  X(ChannelControl)      \
  X(ChannelStats)        \
  X(ScoutStats)          \
  X(ScoutView)           \
  X(RunStats)
