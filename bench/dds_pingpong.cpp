// Round-trip latency over the transport seam: `pong` echoes every sample it gets;
// `ping` sends one, waits for its echo, and repeats, then prints the median and
// p99 round trip in microseconds as JSON. The bound on a lockstep step rate is set
// by this: one step is four one-way hops, two round trips.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "cli/cli.h"
#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/transport/participant.h"
#include "gs/transport/topics.h"

namespace {

using namespace gs;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: dds_pingpong --role ping|pong [--dds V] [--domain D] [--count N]\n"
    "  Round trips over the transport seam: pong echoes, ping measures (median and p99, as JSON).\n"
    "  --role R     ping or pong (required)\n"
    "  --dds V      fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --domain D   the DDS domain (default 0)\n"
    "  --count N    round trips (default 20000)\n"
    "  --help, --version\n";

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"role", "dds", "domain", "count"}, {});
  const std::string role = args.required("role");
  const int domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  const long count = args.integer("count", 20000, 1, 100000000);
  auto dds = transport::open_participant(transport::choose_vendor(args.value("dds")), domain);
  const bool ping = role == "ping";
  if (!ping && role != "pong") throw cli::UsageError("--role: ping or pong");
  auto out = dds->writer<wire::ScoutAction>(ping ? "gs/bench/ping" : "gs/bench/pong", topics::data_qos());
  std::mutex m;
  std::condition_variable cv;
  uint32_t last = 0;
  bool stop = false;
  auto in = dds->subscribe<wire::ScoutAction>(ping ? "gs/bench/pong" : "gs/bench/ping", topics::data_qos(),
                                              [&](const wire::ScoutAction& s) {
                                                if (!ping) {
                                                  if (s.action == 1) {
                                                    std::lock_guard<std::mutex> lock(m);
                                                    stop = true;
                                                    cv.notify_all();
                                                  }
                                                  out.write(s);
                                                  return;
                                                }
                                                std::lock_guard<std::mutex> lock(m);
                                                last = s.step;
                                                cv.notify_all();
                                              });
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  while (out.matched() < 1 || in->matched() < 1) {
    if (Clock::now() > give_up) throw std::runtime_error("no peer matched in 30 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!ping) {
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, std::chrono::minutes(10), [&] { return stop; });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return 0;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the pong's side settle too
  std::vector<double> rtt;
  for (long i = 1; i <= count + 500; ++i) {
    const auto t0 = Clock::now();
    out.write({0, static_cast<uint32_t>(i), 0, 0});
    std::unique_lock<std::mutex> lock(m);
    if (!cv.wait_for(lock, std::chrono::seconds(5), [&] { return last == static_cast<uint32_t>(i); }))
      throw std::runtime_error("lost round trip " + std::to_string(i));
    if (i > 500) rtt.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());  // warm-up
  }
  out.write({0, 0, 0, 1});  // tell the pong to stop
  std::sort(rtt.begin(), rtt.end());
  const auto tenths = [](double us) { return std::round(us * 10) / 10; };  // the 0.1 us it reports to
  std::printf("%s\n", json::line({{"vendor", dds->vendor()},
                                  {"round_trips", rtt.size()},
                                  {"median_us", tenths(rtt[rtt.size() / 2])},
                                  {"p99_us", tenths(rtt[rtt.size() * 99 / 100])}})
                          .c_str());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"dds_pingpong", kUsage}, argc, argv, run); }
