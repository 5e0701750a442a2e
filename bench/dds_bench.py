#!/usr/bin/python3
"""The distributed loop's speed against what DDS allows, for each vendor and mixed.

For each of cyclonedds, fastdds and mixed: the median round trip of a ping-pong
between two processes (dds_pingpong), and the step rate of the whole system
(launch/run, FindingTreat, norm mode: one copy, p = 0, so the link costs nothing and
the loop is all DDS). A lockstep step is four one-way hops, two round trips, so DDS
allows 1 / (2 x RTT) steps per second; the ratio is achieved / allowed.
Writes bench/results/dds.json (atomically) and prints a table.

usage: bench/dds_bench.py [BIN_DIR] [EPISODES] [ROUNDS]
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
env = dict(os.environ)
env["CYCLONEDDS_URI"] = "file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml")
env["FASTRTPS_DEFAULT_PROFILES_FILE"] = os.path.join(ROOT, "launch", "dds", "fastdds_lo.xml")


def round_trip(ping_vendor, pong_vendor, domain):
    pong = subprocess.Popen([os.path.join(BIN, "dds_pingpong"), "--role", "pong", "--dds", pong_vendor,
                             "--domain", str(domain)], env=env)
    out = subprocess.run([os.path.join(BIN, "dds_pingpong"), "--role", "ping", "--dds", ping_vendor, "--domain",
                          str(domain), "--count", "10000"], env=env, capture_output=True, text=True, check=True)
    pong.wait(30)
    return json.loads(out.stdout)


def system_rate(dds, domain):
    run_dir = os.path.join("/tmp", f"gs-dds-bench-{dds}")
    subprocess.run([os.path.join(ROOT, "launch", "run"), "--mode", "norm", "--episodes", EPISODES, "--dds", dds,
                    "--domain", str(domain), "--bin-dir", BIN, "--run-dir", run_dir, "--timeout", "300", "--fresh"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(run_dir, "results.json")) as f:
        return json.load(f)


# The machine's figures swing between runs (shared cores): each vendor is measured
# ROUNDS times, round trip and loop interleaved, and the medians are the row.
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
rows = []
for k, (dds, ping, pong) in enumerate([("cyclonedds", "cyclonedds", "cyclonedds"), ("fastdds", "fastdds", "fastdds"),
                                       ("mixed", "cyclonedds", "fastdds")]):
    rounds = [(round_trip(ping, pong, 81 + k), system_rate(dds, 85 + k)) for _ in range(ROUNDS)]
    rtts = [rtt["median_us"] for rtt, _ in rounds]
    rates = [r["steps_per_second"] for _, r in rounds]
    rtt, rate = statistics.median(rtts), statistics.median(rates)
    allowed = 1e6 / (2 * rtt)
    r = rounds[0][1]
    rows.append({"dds": dds, "rtt_median_us": rtt, "rtt_p99_us": statistics.median(x["p99_us"] for x, _ in rounds),
                 "allowed_steps_per_second": allowed, "steps_per_second": rate, "ratio": rate / allowed,
                 "rounds": ROUNDS, "rtt_median_us_each": rtts, "steps_per_second_each": rates,
                 "episodes": r["episodes"], "steps": r["steps"], "missed_actions": sum(x["missed_actions"] for _, x in rounds)})
    print(f"{dds:11s} RTT {rtt:6.1f} us (each {', '.join(f'{x:.1f}' for x in rtts)})  allowed {allowed:7.0f} steps/s  "
          f"achieved {rate:7.0f} (each {', '.join(f'{x:.0f}' for x in rates)})  ratio {rate / allowed:.2f}")

write_results("dds", "distributed loop over DDS (FindingTreat, 2 scouts, norm mode, loopback)", rows)
