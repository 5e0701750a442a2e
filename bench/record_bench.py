#!/usr/bin/python3
"""What recording costs a run: the same run's steps/s with and without --record.

The main command's run (FindingTreat, mode crc, p 0.1, Cyclone DDS on loopback) for
EPISODES episodes, REPEATS times each way, interleaved so drift hits all alike; the
median of each, and their ratio (with / without; the goal is at least 0.9: recording
costs at most 10%). A third way splits the cost: gs-record --discard on the run's
domain receives every sample and writes nothing, so its ratio is what one more DDS
participant reading every topic costs (each writer sends each sample to it too, and
it takes and acknowledges each), the rest is gs-record's JSON and MCAP. On the 2-core
machine all of it shares the cores with the five processes of the run.
Writes bench/results/record.json (atomically) and prints a table.

usage: bench/record_bench.py [BIN_DIR] [EPISODES] [REPEATS]
"""
import json
import os
import statistics
import subprocess
import sys
import time

from results_file import write_results

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin")
EPISODES = sys.argv[2] if len(sys.argv) > 2 else "3000"
REPEATS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
DOMAIN = 152


def run(way):
    run_dir = "/tmp/gs-record-bench"
    recording = os.path.join(run_dir, "run.mcap")
    record = way == "record"
    cmd = [os.path.join(ROOT, "launch", "run"), "--mode", "crc", "--p", "0.1", "--episodes", EPISODES, "--dds",
           "cyclonedds", "--domain", str(DOMAIN), "--bin-dir", BIN, "--run-dir", run_dir, "--timeout", "300", "--fresh"]
    discard = None
    if way == "discard":  # on the domain well before the run, so matched before its first step; SHUTDOWN ends it
        env = dict(os.environ, CYCLONEDDS_URI="file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml"))
        discard = subprocess.Popen([os.path.join(BIN, "gs-record"), "--discard", "--config",
                                    os.path.join(ROOT, "models", "finding_treat", "config.yaml"), "--domain", str(DOMAIN),
                                    "--dds", "cyclonedds", "--repair-ms", "0"], stdout=subprocess.DEVNULL, env=env)
        time.sleep(1.0)
    subprocess.run(cmd + (["--record", recording] if record else []), check=True, stdout=subprocess.DEVNULL)
    if discard:
        discard.wait(30)
    with open(os.path.join(run_dir, "results.json")) as f:
        r = json.load(f)
    size = os.path.getsize(recording) if record else 0
    if record:
        os.remove(recording)
    return r, size


WAYS = ("without", "discard", "record")
rates = {way: [] for way in WAYS}
sizes, steps = [], 0
for i in range(REPEATS):
    for way in WAYS:
        r, size = run(way)
        rates[way].append(r["steps_per_second"])
        steps = r["steps"]
        if way == "record":
            sizes.append(size)
        print(f"  run {i + 1}/{REPEATS} {way}: {r['steps_per_second']:.0f} steps/s", file=sys.stderr)
without, with_record = statistics.median(rates["without"]), statistics.median(rates["record"])
discarding = statistics.median(rates["discard"])
ratio = with_record / without
# Per step: a state, a frame, a noisy frame and an action and copy-adjust per scout.
messages = steps * (2 + 3 * 2)
row = {"run": f"finding_treat crc p 0.1, {EPISODES} episodes, cyclonedds", "steps": steps,
       "steps_per_second_without": without, "steps_per_second_with_record": with_record, "ratio": ratio,
       "cost_percent": 100 * (1 - ratio), "goal": "ratio >= 0.9",
       "steps_per_second_with_discarding_reader": discarding, "ratio_discarding_reader": discarding / without,
       "runs_without": rates["without"], "runs_with_discarding_reader": rates["discard"],
       "runs_with_record": rates["record"], "recording_bytes": statistics.median(sizes),
       "recording_messages_per_run_at_least": messages}
print(f"without {without:7.0f} steps/s   a discarding reader {discarding:7.0f} ({discarding / without:.3f})   "
      f"with --record {with_record:7.0f} steps/s   ratio {ratio:.3f} (cost {100 * (1 - ratio):.1f}%)   "
      f"recording {row['recording_bytes'] / 1e6:.1f} MB")
write_results("record", "the cost of launch/run --record (gs-record: every topic to MCAP) on the run's steps/s", [row])
