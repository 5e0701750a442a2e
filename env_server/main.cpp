// gs-env-server: owns the world and runs the episodes in lockstep. Each step it
// publishes the state (to the guide only), waits for every scout's action (a
// missing one becomes STAY, and is counted), and steps the world. It records every
// episode and writes the results table at the end.
#include <set>
#include <sstream>
#include <thread>

#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "gs/base/rng.h"
#include "gs/world/world.h"
#include "drop_log.h"
#include "journal.h"
#include "node.h"

namespace {

using namespace gs;
using Clock = std::chrono::steady_clock;


// steps_this_run / seconds is the rate of this process (a resumed run's earlier
// episodes came from the journal).
std::string results_json(const node::Options& o, const std::string& vendor, const std::vector<EpisodeRecord>& runs,
                         long steps_this_run, double seconds) {
  std::vector<int> steps;
  long total = 0;
  int capped = 0, missed = 0, aborted = 0;
  for (const auto& r : runs) {
    steps.push_back(r.steps);
    total += r.steps;
    capped += r.capped;
    missed += r.missed;
    aborted += r.aborted;
  }
  double mean = 0, ci = 0;
  mean_ci95(steps, mean, ci);
  std::ostringstream j;
  j << "{\n  \"scenario\": \"" << scenario_name(o.config.world.scenario) << "\",\n  \"mode\": \"" << mode_name(o.mode)
    << "\",\n  \"p\": " << o.p << ",\n  \"dds\": \"" << vendor << "\",\n  \"seed\": " << o.seed
    << ",\n  \"episodes\": " << runs.size() << ",\n  \"mean_steps\": " << mean << ",\n  \"ci95\": " << ci
    << ",\n  \"capped\": " << capped << ",\n  \"aborted\": " << aborted << ",\n  \"missed_actions\": " << missed << ",\n  \"steps\": " << total
    << ",\n  \"seconds\": " << seconds << ",\n  \"steps_per_second\": "
    << (seconds > 0 ? static_cast<double>(steps_this_run) / seconds : 0)
    << ",\n  \"episode_steps\": [";
  for (size_t i = 0; i < steps.size(); ++i) j << (i ? "," : "") << steps[i];
  // Each episode's play as well as its length: launch/run --compare checks all of it.
  j << "],\n  \"episode_returns\": [";
  for (size_t i = 0; i < runs.size(); ++i) j << (i ? "," : "") << runs[i].team_return;
  j << "],\n  \"episode_missed\": [";
  for (size_t i = 0; i < runs.size(); ++i) j << (i ? "," : "") << runs[i].missed;
  j << "],\n  \"episode_digests\": [";
  for (size_t i = 0; i < runs.size(); ++i) j << (i ? "," : "") << '"' << digest_hex(runs[i].play_digest) << '"';
  j << "]\n}\n";
  return j.str();
}

const std::string kUsage = std::string(
    "usage: gs-env-server --config FILE [options]\n"
    "  Runs the episodes: publishes each step's world state, waits for every scout's\n"
    "  action, steps the world; journals each finished episode and writes the results.\n"
    "  Topics: writes gs/world/state, gs/episode/control; reads gs/scout/action, gs/episode/control.\n"
    "  Exit status: 0 when every episode ran, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --episodes N         episodes to run (default 100)\n"
    "  --max-steps N        the step cap (default 5000)\n"
    "  --step-timeout-ms MS a scout's action this late counts as missing (default 2000)\n"
    "  --on-missing P       stay (a missing action becomes STAY) or abort (the episode ends, marked) (default stay)\n"
    "  --results FILE       write the results as JSON (atomically) at the end\n"
    "  --journal FILE       append each finished episode; a run restarted on it goes on after the last one\n") +
                           node::kCommonUsage;

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, node::option_names({"episodes", "max-steps", "step-timeout-ms", "results", "journal", "on-missing"}), {});
  const node::Options o = node::parse_options(args);
  const long episodes = args.integer("episodes", 100, 1, 100000000);
  const int max_steps = static_cast<int>(args.integer("max-steps", 5000, 1, 100000000));
  const auto step_timeout = std::chrono::milliseconds(args.integer("step-timeout-ms", 2000, 1, 600000));
  const auto results_path = args.value("results");
  const auto journal_path = args.value("journal");
  // What a step with a missing scout does: its action becomes STAY, or the episode ends, marked aborted.
  const std::string on_missing = args.value_or("on-missing", "stay");
  if (on_missing != "stay" && on_missing != "abort")
    throw cli::UsageError("--on-missing: '" + on_missing + "' is not stay or abort");
  node::init_log("gs-env-server");
  node::Inbox inbox;
  node::handle_termination([&] { inbox.close(); });
  auto dds = transport::open_participant(o.vendor, o.domain);
  node::log("vendor %s, domain %d, config %s, mode %s, p %g, seed %llu, %ld episodes", dds->vendor(), o.domain,
            o.config.source.c_str(), mode_name(o.mode), o.p, static_cast<unsigned long long>(o.seed), episodes);

  const int scouts = o.config.world.scouts;
  World world(o.config.world);
  auto state = dds->writer<wire::WorldState>(topics::kWorldState, topics::data_qos());
  auto control = dds->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  auto actions = inbox.subscribe<wire::ScoutAction>(*dds, topics::kScoutAction, topics::data_qos());
  auto controls = inbox.subscribe<wire::EpisodeControl>(*dds, topics::kEpisodeControl, topics::control_qos());

  // Start only when every process says it is matched at its end, and we at ours.
  std::set<uint16_t> ready;
  const std::set<uint16_t> expected = [&] {
    std::set<uint16_t> roles{node::kRoleGuide, node::kRoleProxy};
    for (int i = 1; i <= scouts; ++i) roles.insert(static_cast<uint16_t>(i));
    return roles;
  }();
  auto drain = [&] {
    node::Event e;
    while (inbox.pop(e, Clock::now()))
      if (auto* c = std::get_if<wire::EpisodeControl>(&e); c && c->kind == static_cast<uint8_t>(wire::ControlKind::Ready))
        ready.insert(c->sender);
  };
  const bool all_ready = node::wait_until(
      [&] {
        drain();
        return ready == expected && state.matched() >= 1 && actions->matched() >= scouts &&
               control.matched() >= scouts + 2;
      },
      [&] {
        std::string missing;
        for (uint16_t r : expected)
          if (!ready.count(r))
            missing += (missing.empty() ? "" : ", ") +
                       (r == node::kRoleGuide ? std::string("guide") : r == node::kRoleProxy ? std::string("proxy")
                                                                                              : "scout " + std::to_string(r));
        return "ready: " + (missing.empty() ? std::string("all") : "not yet " + missing);
      },
      std::chrono::seconds(60), inbox);
  if (!all_ready) {
    node::log(inbox.closed() ? "stopped before the run started" : "gave up: not every process became ready in 60 s");
    return inbox.closed() ? 130 : 3;
  }
  node::log("all %zu processes ready; running", expected.size() + 1);  // the others and this one

  // Our own control messages would come back to this process's reader, synchronously,
  // from inside the handler: READY was all we read, so stop reading.
  controls.reset();

  // The run as a state machine, driven by the scouts' actions (on DDS threads) and
  // by the step timeout (on the main thread's tick).
  // A journal from an earlier, interrupted run of the same settings: go on after it.
  Journal journal;
  std::vector<EpisodeRecord> runs;
  if (journal_path) {
    char run_line[512];
    std::snprintf(run_line, sizeof run_line,
                  "{\"journal\": 2, \"config\": \"%s\", \"mode\": \"%s\", \"p\": %g, \"seed\": %llu, \"episodes\": %ld, "
                  "\"max_steps\": %d}",
                  o.config.source.c_str(), mode_name(o.mode), o.p, static_cast<unsigned long long>(o.seed), episodes,
                  max_steps);
    runs = journal.open(*journal_path, run_line);
    if (!runs.empty()) node::log("journal %s: %zu episodes done; going on from episode %zu", journal_path->c_str(),
                                 runs.size(), runs.size());
  }
  std::vector<Action> chosen(static_cast<size_t>(scouts));
  std::vector<uint8_t> have(static_cast<size_t>(scouts));
  Fields fields;
  const auto start = Clock::now();
  auto last_progress = start;
  long total_steps = 0;
  const long resumed_from = static_cast<long>(runs.size());
  auto ep = static_cast<uint32_t>(resumed_from);
  int t = 0, got = 0, reward = 0;
  EpisodeRecord rec;
  Clock::time_point deadline;
  wire::EpisodeControl begin;
  begin.sender = node::kRoleEnvServer;
  begin.seed = o.seed;

  auto publish_state = [&] {
    world.observe(fields);
    state.write({ep, static_cast<uint32_t>(t), reward, static_cast<uint8_t>(world.items_in_play()),
                 std::vector<uint8_t>(fields.begin(), fields.end())});
    std::fill(have.begin(), have.end(), 0);
    std::fill(chosen.begin(), chosen.end(), Action::Stay);
    got = 0;
    deadline = Clock::now() + step_timeout;
  };
  auto start_episode = [&] {
    begin.kind = static_cast<uint8_t>(wire::ControlKind::Start);
    begin.episode = ep;
    control.write(begin);
    world.reset(episode_seed(SeedStream::Eval, o.seed, ep));
    rec = EpisodeRecord{};
    rec.episode = ep;
    t = 0;
    reward = 0;
    publish_state();
  };
  auto end_episode = [&] {
    rec.capped = !world.done() && !rec.aborted;
    total_steps += rec.steps;
    wire::EpisodeControl end = begin;
    end.kind = static_cast<uint8_t>(wire::ControlKind::End);
    end.steps = static_cast<uint32_t>(rec.steps);
    end.capped = rec.capped;
    end.team_return = rec.team_return;
    end.missed_actions = static_cast<uint32_t>(rec.missed);
    control.write(end);
    runs.push_back(rec);
    journal.append(rec);
    const long done = static_cast<long>(runs.size());
    if (Clock::now() - last_progress > std::chrono::seconds(2) || done == episodes) {
      last_progress = Clock::now();
      const double s = std::chrono::duration<double>(last_progress - start).count();
      node::log("episode %ld/%ld, %.0f steps/s, ETA %.0f s", done, episodes, static_cast<double>(total_steps) / s,
                s / static_cast<double>(done - resumed_from) * static_cast<double>(episodes - done));
    }
    if (done == episodes) {
      inbox.close();  // the run is over
      return;
    }
    ++ep;
    start_episode();
  };
  // A scout that misses a step is marked absent: later steps do not wait for it (its
  // action is STAY) until it acts again. With every scout absent (the guide or the
  // proxy is down) each step still waits out the timeout, for the link to come back.
  std::vector<uint8_t> absent(static_cast<size_t>(scouts), 0);
  auto present_all_in = [&] {
    int present = 0;
    for (int i = 0; i < scouts; ++i) {
      if (absent[static_cast<size_t>(i)]) continue;
      ++present;
      if (!have[static_cast<size_t>(i)]) return false;
    }
    return present > 0;
  };
  // Every present scout's action is in, or the step timed out: step the world.
  auto advance = [&] {
    bool newly_missing = false;
    for (int i = 0; i < scouts; ++i) {
      const auto k = static_cast<size_t>(i);
      if (have[k]) continue;
      ++rec.missed;
      if (!absent[k]) {
        absent[k] = 1;
        newly_missing = true;
        node::log("scout %d missing at episode %u step %d (no action in %lld ms): %s", i + 1, ep, t,
                  static_cast<long long>(step_timeout.count()),
                  on_missing == "abort" ? "the episode is aborted" : "it stays until it acts again");
      }
    }
    if (newly_missing && on_missing == "abort") {
      rec.aborted = true;
      return end_episode();
    }
    const StepOutcome out = world.step(chosen);
    reward = out.reward;
    rec.team_return += out.reward;
    rec.steps = t + 1;
    rec.play_digest = world.play_digest();
    if (out.done || t + 1 >= max_steps) return end_episode();
    ++t;
    publish_state();
  };

  node::DropLog drops;
  inbox.dispatch([&](node::Event& event) {
    const auto* a = std::get_if<wire::ScoutAction>(&event);
    if (!a) return;
    if (a->scout < 1 || a->scout > scouts)
      return drops.drop(topics::kScoutAction, "scout: " + std::to_string(a->scout) + ", not 1 to " + std::to_string(scouts));
    if (a->action >= kActionCount)
      return drops.drop(topics::kScoutAction, "action: " + std::to_string(a->action) + ", not 0 to 4");
    const auto i = static_cast<size_t>(a->scout - 1);
    if (absent[i] && a->episode == ep) {  // even a late action says it is alive again
      absent[i] = 0;
      node::log("scout %u back at episode %u step %d", a->scout, ep, t);
    }
    if (a->episode != ep || a->step != static_cast<uint32_t>(t))  // late (after a timeout), or never asked for
      return drops.drop(topics::kScoutAction, "episode/step: " + std::to_string(a->episode) + "/" +
                                                  std::to_string(a->step) + " is not the step in progress");
    if (have[i]) return;
    have[i] = 1;
    chosen[i] = action_from_index(a->action);
    ++got;
    if (present_all_in()) advance();
  });
  if (static_cast<long>(runs.size()) < episodes) inbox.locked(start_episode);
  else inbox.close();  // the journal holds the whole run
  inbox.wait_closed(std::chrono::milliseconds(5), [&] {
    if (got < scouts && Clock::now() >= deadline) advance();
  });
  const bool interrupted = static_cast<long>(runs.size()) < episodes;
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  wire::EpisodeControl bye;
  bye.kind = static_cast<uint8_t>(wire::ControlKind::Shutdown);
  bye.sender = node::kRoleEnvServer;
  control.write(bye);
  const std::string json = results_json(o, dds->vendor(), runs, total_steps, seconds);
  if (results_path) write_file_atomic(*results_path, json);
  std::vector<int> steps;
  for (const auto& r : runs) steps.push_back(r.steps);
  double mean = 0, ci = 0;
  mean_ci95(steps, mean, ci);
  node::log("done: %zu episodes, mean steps %.3f ± %.3f, %.0f steps/s", runs.size(), mean, ci, static_cast<double>(total_steps) / seconds);
  // Give reliable writers a moment to deliver SHUTDOWN before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return interrupted ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-env-server", kUsage.c_str()}, argc, argv, run); }
