// gsctl: the user's tool for looking at and steering a guidescout system.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/cli.h"
#include "frame_command.h"

namespace {

constexpr const char* kUsage =
    "usage: gsctl COMMAND ...\n"
    "  frame encode|decode   show a link frame bit by bit (gsctl frame --help)\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "frame") return gs::frame_command(argc, argv, 2);
    throw gs::cli::UsageError("unknown command '" + command + "'");
  } catch (const gs::cli::UsageError& e) {
    std::fprintf(stderr, "gsctl %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gsctl %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
