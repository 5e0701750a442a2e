#pragma once
// Every program's main: runs the program and turns what escapes it into a clear
// message and an exit status: 2 for bad input (the command line, a config file),
// 1 for anything else. Never a crash or an uncaught exception.
namespace gs::cli {

int main_guard(const char* program, int argc, char** argv, int (*run)(int argc, char** argv));

}  // namespace gs::cli
