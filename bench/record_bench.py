#!/usr/bin/python3
"""What recording costs a run: the same run's steps/s with and without --record.

The main command's run (FindingTreat, mode crc, p 0.1, Cyclone DDS on loopback) for
EPISODES episodes, REPEATS times each way, interleaved so drift hits both alike; the
median of each, and their ratio (with / without; the goal is at least 0.9: recording
costs at most 10%). On the 2-core machine gs-record's encoding and writing share the
cores with the five processes of the run. Also the recording's size and message count.
Writes bench/results/record.json (atomically) and prints a table.

usage: bench/record_bench.py [BIN_DIR] [EPISODES] [REPEATS]
"""
import json
import os
import statistics
import subprocess
import sys

from results_file import write_results

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin")
EPISODES = sys.argv[2] if len(sys.argv) > 2 else "3000"
REPEATS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
DOMAIN = 152


def run(record):
    run_dir = "/tmp/gs-record-bench"
    recording = os.path.join(run_dir, "run.mcap")
    cmd = [os.path.join(ROOT, "launch", "run"), "--mode", "crc", "--p", "0.1", "--episodes", EPISODES, "--dds",
           "cyclonedds", "--domain", str(DOMAIN), "--bin-dir", BIN, "--run-dir", run_dir, "--timeout", "300", "--fresh"]
    subprocess.run(cmd + (["--record", recording] if record else []), check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(run_dir, "results.json")) as f:
        r = json.load(f)
    size = os.path.getsize(recording) if record else 0
    if record:
        os.remove(recording)
    return r, size


rates = {False: [], True: []}
sizes, steps = [], 0
for i in range(REPEATS):
    for record in (False, True):
        r, size = run(record)
        rates[record].append(r["steps_per_second"])
        steps = r["steps"]
        if record:
            sizes.append(size)
        print(f"  run {i + 1}/{REPEATS} {'with' if record else 'without'} --record: {r['steps_per_second']:.0f} steps/s",
              file=sys.stderr)
without, with_record = statistics.median(rates[False]), statistics.median(rates[True])
ratio = with_record / without
# Per step: a state, a frame, a noisy frame and an action and copy-adjust per scout.
messages = steps * (2 + 3 * 2)
row = {"run": f"finding_treat crc p 0.1, {EPISODES} episodes, cyclonedds", "steps": steps,
       "steps_per_second_without": without, "steps_per_second_with_record": with_record, "ratio": ratio,
       "cost_percent": 100 * (1 - ratio), "goal": "ratio >= 0.9", "runs_without": rates[False],
       "runs_with_record": rates[True], "recording_bytes": statistics.median(sizes),
       "recording_messages_per_run_at_least": messages}
print(f"without {without:7.0f} steps/s   with --record {with_record:7.0f} steps/s   ratio {ratio:.3f} "
      f"(cost {100 * (1 - ratio):.1f}%)   recording {row['recording_bytes'] / 1e6:.1f} MB")
write_results("record", "the cost of launch/run --record (gs-record: every topic to MCAP) on the run's steps/s", [row])
