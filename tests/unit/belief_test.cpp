#include "gs/belief/belief_receiver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "gs/config/config.h"
#include "gs/guide/guide.h"
#include "gs/link/channel.h"
#include "gs/world/world.h"
#include "seeded_network.h"

namespace gs {
namespace {

const std::string kModels = std::string(GS_SOURCE_DIR) + "/models/";

struct Team {
  WorldSpec spec;
  std::vector<std::shared_ptr<const QNetwork>> nets;
  CodedLink link, tracking;
  explicit Team(const std::string& scenario)
      : Team(load_config(kModels + scenario + "/config.yaml").world, scenario) {}
  Team(const WorldSpec& world, const std::string& scenario)
      : spec(world),
        nets(scenario.empty() ? seeded_team(spec) : load_model(kModels + scenario, spec.scouts)),
        link(CompactLayout::of(spec), paper_frame_bits(spec), kPaperCopyCap),
        tracking(CompactLayout::tracking(spec), paper_frame_bits(spec), kPaperCopyCap) {}
  std::vector<std::unique_ptr<BeliefReceiver>> receivers(bool tracking_frames = false) const {
    std::vector<std::unique_ptr<BeliefReceiver>> out;
    for (int i = 0; i < spec.scouts; ++i)
      out.push_back(std::make_unique<BeliefReceiver>(spec, i, link, tracking_frames ? &tracking : nullptr, nets,
                                                     BeliefParams{}));
    return out;
  }
};

// A step's frame at the full budget: 10 blocks of 96 bits.
using Frame = std::vector<BitFrame>;
constexpr int kBlocks = 10;

Frame frame_of(CodedEncoder& encoder, const World& w, bool team_locked = false) {
  Fields obs;
  w.observe(obs);
  Frame out(kBlocks);
  encoder.encode({obs, 0, w.items_in_play()}, kBlocks, team_locked, out.data());
  return out;
}

void add_noise(const BinarySymmetricChannel& channel, uint64_t seed, uint64_t episode, uint64_t step, uint32_t receiver,
               Frame& f) {
  for (int c = 0; c < kBlocks; ++c)
    channel.apply({seed, episode, step, receiver, static_cast<uint32_t>(c)}, f[static_cast<size_t>(c)]);
}

bool beam_holds(const BeliefReceiver& r, const World& truth) {
  Fields want, got;
  truth.observe(want);
  return std::any_of(r.hypotheses().begin(), r.hypotheses().end(), [&](const Hypothesis& h) {
    h.world.observe(got);
    return got == want && h.world.items_in_play() == truth.items_in_play();
  });
}

TEST(BeliefReceiver, LocksOnOneCleanFrameAndHoldsUntilThePeerLocks) {
  const Team team("finding_treat");
  auto rx = team.receivers();
  World world(team.spec);
  world.place({0, 0}, {{4, 4}, {2, 2}}, {{1, 3}, {3, 1}});
  CodedEncoder encoder(team.link, nullptr);
  const Frame frame = frame_of(encoder, world);
  EXPECT_EQ(frame[0].size(), 96);
  rx[0]->begin_episode(0);
  EXPECT_TRUE(rx[0]->receive(frame.data(), nullptr, kBlocks));
  EXPECT_TRUE(rx[0]->locked_now());
  EXPECT_EQ(rx[0]->observation(), nullptr);  // scout 2 has not locked: hold still
  rx[0]->on_peer_lock(1, true);
  const Fields* obs = rx[0]->observation();
  ASSERT_NE(obs, nullptr);
  Fields truth;
  world.observe(truth);
  EXPECT_EQ(*obs, truth);
}

TEST(BeliefReceiver, NeverLocksOnFramesNoGuideSends) {
  const Team team("finding_treat");
  auto rx = team.receivers();
  rx[0]->begin_episode(0);
  Frame zeros(kBlocks);
  for (auto& b : zeros) b.reset(96);  // all-zero votes: the Viterbi answer is the zero message, whose CRC fails
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(rx[0]->receive(zeros.data(), nullptr, kBlocks));
  EXPECT_FALSE(rx[0]->tracking());
}

// The filter's belief holds the true state on noisy runs: the team plays whole
// episodes at p = 0.3 and 0.4 with the shipped networks, and at every tracked
// step each scout's beam contains the world as it is.
// With tracking frames, the guide sends the scouts' cells only while every scout
// is locked (as the guide's LockedCopies would hear it).
void play(const Team& team, double p, int episodes, bool tracking_frames, int& tracked, int& held, int& relocks) {
  auto rx = team.receivers(tracking_frames);
  World world(team.spec);
  CodedEncoder encoder(team.link, tracking_frames ? &team.tracking : nullptr);
  const BinarySymmetricChannel channel(p);
  std::vector<Action> actions(static_cast<size_t>(team.spec.scouts));
  for (int e = 0; e < episodes; ++e) {
    world.reset(episode_seed(SeedStream::Eval, 5, static_cast<uint64_t>(e)));
    for (auto& r : rx) r->begin_episode(static_cast<uint64_t>(e));
    for (int t = 0; t < 60 && !world.done(); ++t) {
      const bool team_locked = std::all_of(rx.begin(), rx.end(), [](const auto& r) { return r->locked(); });
      const Frame sent = frame_of(encoder, world, team_locked);
      for (size_t i = 0; i < rx.size(); ++i) {
        Frame copy = sent;
        add_noise(channel, 9, static_cast<uint64_t>(e), static_cast<uint64_t>(t), static_cast<uint32_t>(i + 1), copy);
        rx[i]->receive(copy.data(), nullptr, kBlocks);
      }
      for (size_t i = 0; i < rx.size(); ++i)
        for (size_t j = 0; j < rx.size(); ++j)
          if (i != j) rx[j]->on_peer_lock(static_cast<int>(i), rx[i]->locked());
      for (size_t i = 0; i < rx.size(); ++i) {
        relocks += rx[i]->lost_now() ? 1 : 0;
        if (rx[i]->tracking()) {
          ++tracked;
          held += beam_holds(*rx[i], world) ? 1 : 0;
        }
        const Fields* obs = rx[i]->observation();
        actions[i] = obs ? team.nets[i]->greedy(*obs) : Action::Stay;
        if (obs && e % 7 == 0 && t == 1) actions[i] = Action::Left;  // off-policy moves the peer must infer
        rx[i]->acted(actions[i]);
      }
      world.step(actions);
    }
  }
}

TEST(BeliefReceiver, BeamHoldsTheTrueStateOnNoisyRunsWithFullOrTrackingFrames) {
  for (const char* scenario : {"finding_treat", "spread"})
    for (bool tracking_frames : {false, true}) {
      int tracked = 0, held = 0, relocks = 0;
      const Team team(scenario);
      play(team, 0.3, 60, tracking_frames, tracked, held, relocks);
      EXPECT_GT(tracked, 100) << scenario;
      EXPECT_EQ(held, tracked) << scenario << " p 0.3, tracking frames " << tracking_frames;
      tracked = held = relocks = 0;
      play(team, 0.4, 60, tracking_frames, tracked, held, relocks);
      EXPECT_GT(tracked, 100) << scenario;
      EXPECT_GE(held, 0.97 * tracked) << scenario << " p 0.4, " << relocks << " relocks, tracking frames "
                                      << tracking_frames;
    }
}

TEST(BeliefReceiver, BeamHoldsTheTrueStateWithThreeFourAndEightScouts) {
  // Bigger worlds, more peers to predict, every lock to hear: 7x7 with 3 scouts,
  // Spread 5x5 with 4, 10x10 with 8 (untrained networks: collisions and loops).
  const WorldSpec worlds[] = {{Scenario::FindingTreat, 7, 3, 3, {}},
                              {Scenario::Spread, 5, 4, 4, {}},
                              {Scenario::FindingTreat, 10, 8, 8, {}}};
  for (const WorldSpec& spec : worlds)
    for (double p : {0.2, 0.35}) {
      const Team team(spec, "");
      int tracked = 0, held = 0, relocks = 0;
      play(team, p, 6, true, tracked, held, relocks);
      EXPECT_GT(tracked, 6 * 20 * spec.scouts) << spec.scouts << " scouts, p " << p;
      EXPECT_EQ(held, tracked) << spec.scouts << " scouts, p " << p << ", " << relocks << " relocks";
    }
}

TEST(BeliefReceiver, SumsFramesWhereOneCannotCarryTheState) {
  // At p = 0.4 a 960-bit frame carries ~8 bits reliably (targets.md): a 41-bit state
  // needs several. The lock still comes, and it is right.
  const Team team("finding_treat");
  auto rx = team.receivers();
  World world(team.spec);
  CodedEncoder encoder(team.link, nullptr);
  const BinarySymmetricChannel channel(0.4);
  int multi = 0;
  for (int e = 0; e < 40; ++e) {
    world.reset(episode_seed(SeedStream::Eval, 8, static_cast<uint64_t>(e)));
    rx[0]->begin_episode(0);
    int t = 0;
    for (; t < 30 && !rx[0]->tracking(); ++t) {
      Frame copy = frame_of(encoder, world);
      add_noise(channel, 4, static_cast<uint64_t>(e), static_cast<uint64_t>(t), 1, copy);
      rx[0]->receive(copy.data(), nullptr, kBlocks);
    }
    ASSERT_TRUE(rx[0]->tracking()) << "episode " << e;
    EXPECT_TRUE(beam_holds(*rx[0], world)) << "episode " << e;
    EXPECT_NEAR(rx[0]->flip_rate(), 0.4, 0.05);
    multi += rx[0]->frames_to_lock() > 1 ? 1 : 0;
  }
  EXPECT_GT(multi, 20);
}

TEST(BeliefReceiver, ATrackItCannotExplainIsLostAndFoundAgain) {
  const Team team("finding_treat");
  auto rx = team.receivers();
  World world(team.spec), elsewhere(team.spec);
  world.place({0, 0}, {{4, 4}, {2, 2}}, {{1, 3}, {3, 1}});
  elsewhere.place({0, 1}, {{3, 4}, {2, 0}}, {{1, 2}, {4, 1}});
  CodedEncoder encoder(team.link, nullptr);
  Frame frame = frame_of(encoder, world);
  rx[0]->begin_episode(0);
  rx[0]->receive(frame.data(), nullptr, kBlocks);
  ASSERT_TRUE(rx[0]->tracking());
  // The world jumps (as after a desync): a clean frame of another state decodes on
  // its own and beats every hypothesis, so the track is lost at once ...
  frame = frame_of(encoder, elsewhere);
  rx[0]->receive(frame.data(), nullptr, kBlocks);
  EXPECT_TRUE(rx[0]->lost_now());
  EXPECT_FALSE(rx[0]->tracking());
  EXPECT_EQ(rx[0]->observation(), nullptr);
  // ... and found again from the frames that follow.
  rx[0]->receive(frame.data(), nullptr, kBlocks);
  EXPECT_TRUE(rx[0]->locked_now());
  EXPECT_TRUE(beam_holds(*rx[0], elsewhere));
}

}  // namespace
}  // namespace gs
