#!/usr/bin/python3
"""What recording and the live view cost a run: the same run's steps/s without them,
with --record, with --view, and with a DDS recorder that subscribes to every topic.

The main command's run (FindingTreat, mode crc, p 0.1, Cyclone DDS on loopback) for
EPISODES episodes, REPEATS times each way, interleaved so drift hits all alike; the
median of each, and the ratios to the run without (the goal is at least 0.9: each
costs at most 10%). --record: each process records what it writes (its tap) and
gs-record --merge makes the MCAP file after the run, outside its time. --view:
gs-view serves the page and the Foxglove protocol while a client (the npm Foxglove
client, when tests/web has it) is subscribed to every channel; the env server and
the scouts publish every 100th episode for it. "subscribing recorder": gs-record
--discard on the run's domain, what recording by subscribing costs (each writer
sends each sample to one more process, which takes and acknowledges each); that is
why launch/run records by taps. On the 2-core machine all of it shares the cores
with the five processes of the run.
Writes bench/results/record.json (atomically) and prints a table.

usage: bench/record_bench.py [BIN_DIR] [EPISODES] [REPEATS]
"""
import json
import os
import socket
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


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def view_client(port):
    """The npm Foxglove client subscribed to gs-view for the run's whole length (None without node)."""
    script = os.path.join(ROOT, "tests", "web", "foxglove_view_client.mjs")
    if not os.path.isdir(os.path.join(ROOT, "tests", "web", "node_modules", "@foxglove")):
        return None
    for _ in range(100):  # until gs-view listens
        try:
            socket.create_connection(("127.0.0.1", port), 0.1).close()
            break
        except OSError:
            time.sleep(0.05)
    return subprocess.Popen(["node", script, f"ws://127.0.0.1:{port}/ws", "2", "2", "--stay"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def run(way):
    run_dir = "/tmp/gs-record-bench"
    recording = os.path.join(run_dir, "run.mcap")
    cmd = [os.path.join(ROOT, "launch", "run"), "--mode", "crc", "--p", "0.1", "--episodes", EPISODES, "--dds",
           "cyclonedds", "--domain", str(DOMAIN), "--bin-dir", BIN, "--run-dir", run_dir, "--timeout", "300", "--fresh"]
    side = None
    if way == "subscribing":  # on the domain well before the run, so matched before its first step; SHUTDOWN ends it
        env = dict(os.environ, CYCLONEDDS_URI="file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml"))
        side = subprocess.Popen([os.path.join(BIN, "gs-record"), "--discard", "--config",
                                 os.path.join(ROOT, "models", "finding_treat", "config.yaml"), "--domain", str(DOMAIN),
                                 "--dds", "cyclonedds", "--repair-ms", "0"], stdout=subprocess.DEVNULL, env=env)
        time.sleep(1.0)
    if way == "record":
        cmd += ["--record", recording]
    port = free_port()
    if way == "view":
        cmd += ["--view", str(port)]
    launched = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    client = view_client(port) if way == "view" else None
    if launched.wait() != 0:
        raise SystemExit(f"launch/run exited {launched.returncode} ({way})")
    for p in (side, client):
        if p:
            p.terminate() if p is client else p.wait(30)
    with open(os.path.join(run_dir, "results.json")) as f:
        r = json.load(f)
    size = os.path.getsize(recording) if way == "record" else 0
    if way == "record":
        os.remove(recording)
    return r, size


WAYS = ("without", "record", "view", "subscribing")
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
median = {way: statistics.median(rates[way]) for way in WAYS}
without = median["without"]
row = {"run": f"finding_treat crc p 0.1, {EPISODES} episodes, cyclonedds", "steps": steps,
       "steps_per_second_without": without, "goal": "ratio >= 0.9 for --record and --view",
       "recording_bytes": statistics.median(sizes)}
for way in WAYS[1:]:
    row[f"steps_per_second_{way}"] = median[way]
    row[f"ratio_{way}"] = median[way] / without
for way in WAYS:
    row[f"runs_{way}"] = rates[way]
print("   ".join(f"{way} {median[way]:7.0f} steps/s" + ("" if way == "without" else f" ({median[way] / without:.3f})")
                 for way in WAYS) + f"   recording {row['recording_bytes'] / 1e6:.1f} MB")
write_results("record", "the cost of launch/run --record (taps merged to MCAP) and --view on the run's steps/s, "
              "against a recorder subscribing to every topic", [row])
