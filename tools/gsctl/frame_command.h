#pragma once
// `gsctl frame encode|decode`: look at link traffic bit by bit.
namespace gs {

// Returns the process exit status; throws cli::UsageError on bad input.
int frame_command(int argc, char** argv, int first);
extern const char* const kFrameUsage;  // what `gsctl frame --help` prints

}  // namespace gs
