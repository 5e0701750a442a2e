#include "main_guard.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli.h"
#include "gs/config/config.h"

namespace gs::cli {

namespace {

bool asks(int argc, char** argv, const char* option) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], option) == 0) return true;
  return false;
}

}  // namespace

const char* version_line(const char* program) {
  static thread_local std::string line;
  line = std::string(program) + " (guidescout) " + GS_VERSION;
  return line.c_str();
}

int main_guard(const Program& program, int argc, char** argv, int (*run)(int argc, char** argv)) {
  if (asks(argc, argv, "--help") || asks(argc, argv, "-h")) {
    std::fputs(program.usage, stdout);
    return 0;
  }
  if (asks(argc, argv, "--version")) {
    std::printf("%s\n", version_line(program.name));
    return 0;
  }
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", program.name, e.what(), program.name);
    return 2;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: %s\n", program.name, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.name, e.what());
    return 1;
  }
}

std::string program_path() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw std::runtime_error(std::string("cannot read /proc/self/exe: ") + std::strerror(errno));
  return std::string(path, static_cast<size_t>(n));
}

}  // namespace gs::cli
