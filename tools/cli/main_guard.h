#pragma once
// Every program's main: answers --help (its usage, every option with its default)
// and --version, runs the program, and turns what escapes it into a clear message
// and an exit status: 2 for bad input (the command line, a config file), 1 for
// anything else. Never a crash or an uncaught exception.
#include <string>

namespace gs::cli {

struct Program {
  const char* name;   // as the user types it: "gs-eval"
  const char* usage;  // what --help prints: the synopsis, then every option and its default
};

int main_guard(const Program& program, int argc, char** argv, int (*run)(int argc, char** argv));

// "gs-eval (guidescout) 0.1.0", what --version prints.
const char* version_line(const char* program);

// This executable's path, from /proc/self/exe (its folder holds the programs and
// plugins installed beside it). Throws std::runtime_error when it cannot be read.
std::string program_path();

}  // namespace gs::cli
