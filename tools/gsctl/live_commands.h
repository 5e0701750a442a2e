#pragma once
// `gsctl noise` and `gsctl stats`: steer and watch a running system over DDS.
namespace gs {

int noise_command(int argc, char** argv, int first);
int stats_command(int argc, char** argv, int first);
int ls_command(int argc, char** argv, int first);
extern const char* const kNoiseUsage;  // what `gsctl noise --help` prints
extern const char* const kStatsUsage;
extern const char* const kLsUsage;

// Unless the caller has set them, the DDS profiles launch/run gives its processes
// (loopback, launch/dds/*.xml), so that gsctl finds a run with --domain and --dds alone.
void use_launch_profiles();

}  // namespace gs
