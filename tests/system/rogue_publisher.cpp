// A rogue participant for the system tests: for --seconds it floods every topic of
// the system with malformed samples (wrong lengths, bit lengths past the payload,
// absurd episode numbers, out-of-range actions, ids and copies, unknown kinds and
// channel models). Every process must drop and count them, and no result may change.
#include <chrono>
#include <cstdio>
#include <thread>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "gs/transport/participant.h"
#include "gs/transport/topics.h"

namespace {

using namespace gs;

constexpr const char* kUsage =
    "usage: rogue_publisher [--dds V] [--domain D] [--seconds S] [--scouts M] [--forge-shutdown]\n"
    "  Floods every topic of a run with malformed samples (a test's outsider).\n"
    "  --dds V            fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --domain D         the run's DDS domain (default 0)\n"
    "  --seconds S        how long to flood (default 3)\n"
    "  --scouts M         the run's scouts, for their per-scout topics (default 2)\n"
    "  --forge-shutdown   instead, write SHUTDOWNs on gs/episode/control and gs/run/control\n"
    "  --help, --version\n";

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"dds", "domain", "seconds", "scouts"}, {"forge-shutdown"});
  auto dds = transport::open_participant(transport::choose_vendor(args.value("dds")),
                                         static_cast<int>(args.integer("domain", 0, 0, 232)));
  const auto seconds = std::chrono::milliseconds(static_cast<long>(1000 * args.real("seconds", 3, 0, 600)));
  const int scouts = static_cast<int>(args.integer("scouts", 2, 1, 64));
  if (args.flag("forge-shutdown")) {
    // The scouts' topic and the guide's and proxy's.
    auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
    auto run_control = dds->writer<wire::EpisodeControl>(topics::kRunControl, topics::control_qos());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
    // A well-formed lie: a SHUTDOWN as the env server sends it. Only authentication
    // (DDS Security) can keep it out.
    wire::EpisodeControl bye;
    bye.kind = static_cast<uint8_t>(wire::ControlKind::Shutdown);
    bye.sender = 901;
    const auto end = std::chrono::steady_clock::now() + seconds;
    long sent = 0;
    while (std::chrono::steady_clock::now() < end) {
      control.write(bye);
      run_control.write(bye);
      sent += 2;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::printf("rogue: sent %ld forged SHUTDOWNs (matched readers: %d and %d)\n", sent, control.matched(),
                run_control.matched());
    return 0;
  }

  auto tx = dds->writer<wire::LinkFrame>(topics::kLinkTx, topics::data_qos());
  std::vector<transport::Writer<wire::LinkFrame>> rx;
  for (int id = 1; id <= scouts; ++id) rx.push_back(dds->writer<wire::LinkFrame>(topics::link_rx(id), topics::data_qos()));
  auto state = dds->writer<wire::WorldState>(topics::kWorldState, topics::data_qos());
  auto action = dds->writer<wire::ScoutAction>(topics::kScoutAction, topics::data_qos());
  auto adjust = dds->writer<wire::CopyAdjust>(topics::kCopyAdjust, topics::data_qos());
  std::vector<transport::Writer<wire::CopyAdjust>> feedback;  // belief scouts' peer feedback
  for (int id = 1; id <= scouts; ++id)
    feedback.push_back(dds->writer<wire::CopyAdjust>(topics::link_feedback(id), topics::data_qos()));
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto channel = dds->writer<wire::ChannelControl>(topics::kChannelControl, topics::channel_control_qos());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
  const auto end = std::chrono::steady_clock::now() + seconds;
  long sent = 0;
  for (uint32_t i = 1; std::chrono::steady_clock::now() < end; ++i) {
    wire::LinkFrame f;
    f.episode = 4000000000U;
    f.copies = 0;  // no copies
    f.bit_length = 96;
    tx.write(f);
    f.copies = 3;
    f.bit_length = 5000;  // past the payload and any frame
    f.bits.assign(10, 0xAA);
    tx.write(f);
    f.bit_length = 96;  // the right layout, too few bytes
    for (auto& w : rx) w.write(f);
    f.copies = 200;  // more copies than anyone votes
    f.bits.assign(8000, 0x55);
    for (auto& w : rx) w.write(f);
    state.write({0, i, 0, 2, {1, 2, 3}});                           // wrong field count
    state.write({0, i, 0, 2, {0, 0, 200, 1, 2, 2, 3, 3, 4, 4}});      // off the grid
    state.write({4000000000U, 7, 0, 2, {0, 0, 1, 1, 2, 2, 3, 3, 4, 4}});  // an episode that is not running
    action.write({0, 0, 99, 1});                                   // no such scout
    action.write({0, 0, 1, 9});                                    // no such action
    adjust.write({0, 0, 0, true, 5});                              // no such scout
    adjust.write({0, 0, 1, true, 200});                            // absurd copies
    adjust.write({4000000000U, 3, 1, true, 0});                    // a frame never sent
    for (auto& w : feedback) w.write({0, 0, 99, true, 0, true});   // no such scout
    wire::EpisodeControl c;
    c.kind = 77;  // no such kind
    control.write(c);
    channel.write({i, "zzz", 0.1, 32, 0.1, 64, 1});                // no such channel model
    channel.write({i + 1000000U, "bsc", 3.0, 32, 0.1, 64, 1});     // p outside [0, 0.5]
    sent += 16 + 3 * scouts;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  std::printf("rogue: sent %ld malformed samples\n", sent);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"rogue_publisher", kUsage}, argc, argv, run); }
