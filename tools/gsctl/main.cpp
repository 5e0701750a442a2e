// gsctl: the user's tool for looking at and steering a guidescout system.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/cli.h"
#include "frame_command.h"
#include "live_commands.h"

namespace {

constexpr const char* kUsage =
    "usage: gsctl COMMAND ...\n"
    "  frame encode|decode   show a link frame bit by bit (gsctl frame --help)\n"
    "  noise --p P [--model bsc|gilbert_elliott|fading|erasure] [--burst BITS] [--depth D] [--period STEPS]\n"
    "        [--seed N] [--domain D] [--dds V]\n"
    "                        change the running channel proxy's channel; waits until it is in force\n"
    "  stats [--domain D] [--dds V] [--listen-ms MS]\n"
    "                        per-scout frames, bit error rate, check failures and V, live\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "frame") return gs::frame_command(argc, argv, 2);
    if (command == "noise") return gs::noise_command(argc, argv, 2);
    if (command == "stats") return gs::stats_command(argc, argv, 2);
    throw gs::cli::UsageError("unknown command '" + command + "'");
  } catch (const gs::cli::UsageError& e) {
    std::fprintf(stderr, "gsctl %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gsctl %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
