// gsctl: the user's tool for looking at and steering a guidescout system.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "frame_command.h"
#include "live_commands.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  const char* const* usage;
  int (*run)(int argc, char** argv, int first);
};

const Command kCommands[] = {
    {"frame", "show a link frame bit by bit", &gs::kFrameUsage, gs::frame_command},
    {"noise", "change the running channel proxy's channel", &gs::kNoiseUsage, gs::noise_command},
    {"stats", "per-scout frames, bit error rate, check failures and V, live", &gs::kStatsUsage, gs::stats_command},
    {"ls", "the participants and topics on a domain, with their writers and readers", &gs::kLsUsage, gs::ls_command},
};

void print_usage(FILE* out) {
  std::fputs("usage: gsctl COMMAND [options]   (gsctl COMMAND --help: its options)\n", out);
  for (const Command& c : kCommands) std::fprintf(out, "  %-6s %s\n", c.name, c.summary);
  std::fputs("  --help, --version\n", out);
}

bool asks_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h") {
    print_usage(stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("%s\n", gs::cli::version_line("gsctl"));
    return 0;
  }
  for (const Command& c : kCommands) {
    if (command != c.name) continue;
    if (asks_help(argc, argv)) {
      std::fputs(*c.usage, stdout);
      return 0;
    }
    try {
      gs::use_launch_profiles();
      return c.run(argc, argv, 2);
    } catch (const gs::cli::UsageError& e) {
      std::fprintf(stderr, "gsctl %s: %s (see gsctl %s --help)\n", c.name, e.what(), c.name);
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gsctl %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "gsctl: unknown command '%s' (frame, noise, stats, ls)\n", command.c_str());
  return 2;
}
