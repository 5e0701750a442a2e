#pragma once
// `gsctl noise` and `gsctl stats`: steer and watch a running system over DDS.
namespace gs {

int noise_command(int argc, char** argv, int first);
int stats_command(int argc, char** argv, int first);

}  // namespace gs
