// Core speed: the world alone, the link path per step, and a whole in-process
// evaluation step, each beside the seed's figure (shared/reference/seed-facts.md).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gs/base/rng.h"
#include "gs/guide/guide.h"
#include "gs/link/channel.h"
#include "gs/link/codec.h"
#include "gs/link/coded_link.h"
#include "gs/link/vote.h"
#include "gs/scout/scout.h"
#include "gs/sim/evaluation.h"
#include "gs/sim/session.h"
#include "gs/world/world.h"
#include "harness.h"

namespace {

using namespace gs;

volatile long g_sink;  // keeps the optimiser from dropping measured work

double world_steps() {
  World world(WorldSpec::finding_treat());
  Rng rng(1);
  uint64_t episode = 0;
  world.reset(episode);
  std::vector<Action> actions(2);
  return bench::rate([&](long n) {
    long reward = 0;
    for (long i = 0; i < n; ++i) {
      for (auto& a : actions) a = action_from_index(static_cast<int>(rng.uniform(kActionCount)));
      const StepOutcome out = world.step(actions);
      reward += out.reward;
      if (out.done) world.reset(++episode);
    }
    g_sink = reward;
  });
}

// Encode, 9 copies through BSC(0.1) to each of 2 scouts, vote, decode.
double link_steps() {
  const FrameLayout layout{WorldSpec::finding_treat().field_count(), Check::Crc8};
  const BinarySymmetricChannel bsc(0.1);
  const Fields fields = {0, 0, 1, 2, 3, 4, 2, 2, 4, 4};
  std::vector<BitFrame> copies(9);
  BitFrame frame, voted;
  Message message;
  uint64_t step = 0;
  return bench::rate([&](long n) {
    long failures = 0;
    for (long i = 0; i < n; ++i, ++step) {
      encode_frame(layout, fields, -5, frame);
      for (uint32_t scout = 1; scout <= 2; ++scout) {
        for (uint32_t c = 0; c < 9; ++c) {
          copies[c] = frame;
          bsc.apply({1, 0, step, scout, c}, copies[c]);
        }
        majority_vote(copies.data(), 9, voted);
        decode_frame(layout, voted, message);
        failures += message.verdict == Verdict::Failed;
      }
    }
    g_sink = failures;
  });
}

// A whole evaluation step as the report's CRC model runs it (adaptive V, CRC-8,
// recoverer), with random actions in place of the Q-network.
double session_steps(double p) {
  const WorldSpec spec = WorldSpec::finding_treat();
  const FrameLayout layout{spec.field_count(), Check::Crc8};
  const AdaptiveCopiesParams adaptive;
  std::vector<Scout> scouts;
  for (int i = 0; i < spec.scouts; ++i)
    scouts.emplace_back(spec, i, ScoutLink{layout, true, {}}, std::make_unique<AdaptiveCopies>(adaptive),
                        std::make_unique<RandomPolicy>(7, i));
  Session session(spec, std::make_unique<Guide>(layout, std::make_unique<AdaptiveCopies>(adaptive)),
                  std::move(scouts), std::make_unique<BinarySymmetricChannel>(p), SessionSeeds{});
  uint64_t episode = 0;
  return bench::rate([&](long n) {
    long steps = 0;
    while (steps < n) steps += session.run_episode(episode++, 5000).steps;
    g_sink = steps;
  });
}

// The report's evaluation of the shipped FindingTreat model, one mode at a time,
// on one thread (gs::evaluate, as gs-eval runs it).
double evaluation_steps(EvalMode mode, double p, int episodes = 2000) {
  const Config config = load_config(std::string(GS_SOURCE_DIR) + "/models/finding_treat/config.yaml");
  const auto nets = load_model(config.model_dir, config.world.scouts);
  EvalSpec spec;
  spec.modes = {mode};
  spec.ps = {p};
  spec.episodes = episodes;
  spec.threads = 1;
  double rate = 0;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto rows = evaluate(config.world, config.link, nets, spec, [](const EvalProgress&) {});
    rate = std::max(rate, static_cast<double>(rows[0].steps) / rows[0].seconds);
  }
  return rate;
}

// One decode of FindingTreat's coded frame (41 bits, K = 15: 16,384 states): with a
// vote against the codeword (through the trellis), or clean (the votes agree with a
// codeword, which the certified shortcut answers without the trellis).
double viterbi_decodes(bool clean) {
  const CompactLayout layout = CompactLayout::of(WorldSpec::finding_treat());
  CodedLink link(layout, 96, 10);
  BitFrame coded, message;
  link.codeword({0, 0, 1, 2, 3, 4, 2, 2, 4, 4}, 2, coded);
  std::vector<int> soft(static_cast<size_t>(coded.size()));
  for (int i = 0; i < coded.size(); ++i) soft[static_cast<size_t>(i)] = coded.bit(i) ? 3 : -3;
  ViterbiDecoder decoder(layout.frame_bits());
  return bench::rate([&](long n) {
    long ones = 0;
    for (long i = 0; i < n; ++i) {
      if (!clean) soft[static_cast<size_t>(i % coded.size())] *= -1;  // a different input each time
      decoder.decode(soft.data(), message);
      ones += message.bit(0);
    }
    g_sink = ones;
  });
}

// FindingTreat frames as a scout receives them: V blocks of 96 bits over BSC(p)
// (V near what the guide sends there: ~4 blocks at p = 0.1, 10 at p = 0.4), as
// libfec's symbols; decoded by one path (the trellis alone) or by decode().
enum class DecodePath { Portable, Avx2, Avx512, Decode };
double typical_frame_decodes(double p, int copies, DecodePath path) {
  const CompactLayout layout = CompactLayout::of(WorldSpec::finding_treat());
  CodedLink link(layout, 96, 10);
  const BinarySymmetricChannel bsc(p);
  std::vector<std::vector<int>> frames(64, std::vector<int>(static_cast<size_t>(link.coded_bits()), 0));
  std::vector<std::vector<unsigned char>> symbols(frames.size(), std::vector<unsigned char>(frames[0].size()));
  std::vector<BitFrame> blocks(static_cast<size_t>(copies));
  BitFrame coded, message;
  for (size_t f = 0; f < frames.size(); ++f) {
    link.codeword({static_cast<uint8_t>(f % 5), static_cast<uint8_t>(f / 5 % 5), 1, 2, 3, 4, 2, 2, 4, 4}, 2, coded);
    link.spread(coded, copies, blocks.data());
    for (int c = 0; c < copies; ++c) bsc.apply({1, f, 0, 1, static_cast<uint32_t>(c)}, blocks[static_cast<size_t>(c)]);
    link.gather(blocks.data(), nullptr, copies, frames[f].data());
    ViterbiDecoder::quantise(frames[f].data(), link.coded_bits(), symbols[f].data());
  }
  ViterbiDecoder decoder(layout.frame_bits());
  const ViterbiTrellis trellis = path == DecodePath::Avx512 ? ViterbiTrellis::Avx512
                                 : path == DecodePath::Avx2 ? ViterbiTrellis::Avx2
                                                            : ViterbiTrellis::Portable;
  return bench::rate([&](long n) {
    long ones = 0;
    for (long i = 0; i < n; ++i) {
      const size_t f = static_cast<size_t>(i) % frames.size();
      if (path == DecodePath::Decode)
        decoder.decode(frames[f].data(), message);
      else
        decoder.decode_trellis(symbols[f].data(), trellis, message);
      ones += message.bit(0);
    }
    g_sink = ones;
  });
}

void record_decodes(std::vector<bench::Result>& results) {
  for (const auto& [p, copies] : {std::pair{0.1, 4}, std::pair{0.4, 10}}) {
    const std::string frame = "FindingTreat frame, " + std::to_string(copies) + " blocks over BSC(p=" + (p < 0.2 ? "0.1" : "0.4") + ")";
    bench::record(results, {"Viterbi trellis, libfec portable C: " + frame, "decode",
                            typical_frame_decodes(p, copies, DecodePath::Portable), 0, "no counterpart in the seed"});
    if (ViterbiDecoder::available(ViterbiTrellis::Avx2))
      bench::record(results, {"Viterbi trellis, AVX2: " + frame, "decode", typical_frame_decodes(p, copies, DecodePath::Avx2), 0,
                              "no counterpart in the seed"});
    if (ViterbiDecoder::available(ViterbiTrellis::Avx512))
      bench::record(results, {"Viterbi trellis, AVX-512: " + frame, "decode", typical_frame_decodes(p, copies, DecodePath::Avx512),
                              0, "no counterpart in the seed"});
    bench::record(results, {"ViterbiDecoder::decode (certified shortcut, else the trellis): " + frame, "decode",
                            typical_frame_decodes(p, copies, DecodePath::Decode), 0, "no counterpart in the seed"});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "bench/results/core.json";
  std::vector<bench::Result> results;
  bench::record(results, {"env step, FindingTreat, random actions", "step", world_steps(), 194000,
                     "seed env.step alone, random actions"});
  bench::record(results, {"link path, 2 scouts, V=9, BSC p=0.1", "step", link_steps(), 65,
                     "seed full evaluation step, noise handling on, p=0.1 (89% of it is voting and noise)"});
  bench::record(results, {"evaluation step, crc mode, p=0.1, random policy", "step", session_steps(0.1), 65,
                     "seed full evaluation step, noise handling on, p=0.1"});
  bench::record(results, {"evaluation step, crc mode, p=0, random policy", "step", session_steps(0.0), 192,
                     "seed full evaluation step, noise handling on, p=0"});
  bench::record(results, {"gs-eval norm mode (p=0), shipped model, 1 thread", "step", evaluation_steps(EvalMode::Norm, 0),
                     3357, "seed full evaluation step, no handling, p=0"});
  bench::record(results, {"gs-eval noised mode, p=0.1, shipped model, 1 thread", "step",
                     evaluation_steps(EvalMode::Noised, 0.1), 3357, "seed full evaluation step, no handling, p=0"});
  bench::record(results, {"gs-eval crc mode, p=0.1, shipped model, 1 thread", "step", evaluation_steps(EvalMode::Crc, 0.1),
                     65, "seed full evaluation step, noise handling on, p=0.1"});
  bench::record(results, {"gs-eval checksum mode, p=0.1, shipped model, 1 thread", "step",
                     evaluation_steps(EvalMode::Checksum, 0.1), 65, "seed full evaluation step, noise handling on, p=0.1"});
  record_decodes(results);
  bench::record(results, {"Viterbi decode through the trellis, K=15 r=1/6, 41 bits (the CPU's trellis)", "decode",
                     viterbi_decodes(false), 0, "no counterpart in the seed"});
  bench::record(results, {"decode of a clean coded frame (votes agree with a codeword)", "decode", viterbi_decodes(true), 0,
                     "no counterpart in the seed"});
  bench::record(results, {"gs-eval belief mode, p=0, shipped model, 1 thread", "step",
                     evaluation_steps(EvalMode::Belief, 0, 300), 192, "seed full evaluation step, noise handling on, p=0"});
  bench::record(results, {"gs-eval belief mode, p=0.1, shipped model, 1 thread", "step",
                     evaluation_steps(EvalMode::Belief, 0.1, 300), 65, "seed full evaluation step, noise handling on, p=0.1"});
  bench::record(results, {"gs-eval belief mode, p=0.4, shipped model, 1 thread", "step",
                     evaluation_steps(EvalMode::Belief, 0.4, 300), 65, "seed full evaluation step, noise handling on, p=0.1"});
  bench::report("core (FindingTreat 5x5, 2 scouts, 2 treats)", results, out);
  return 0;
}
