#!/usr/bin/python3
"""The distributed loop's speed against what DDS allows, for each vendor and mixed.

For each of cyclonedds, fastdds and mixed: the median round trip of a ping-pong
between two processes (dds_pingpong), and the step rate of the whole system
(launch/run, FindingTreat, norm mode: one copy, p = 0, so the link costs nothing and
the loop is all DDS). A lockstep step is four one-way hops, two round trips, so DDS
allows 1 / (2 x RTT) steps per second; the ratio is achieved / allowed.
Writes bench/results/dds.json (atomically) and prints a table.

usage: bench/dds_bench.py [BIN_DIR] [EPISODES]
"""
import json
import os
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


rows = []
for k, (dds, ping, pong) in enumerate([("cyclonedds", "cyclonedds", "cyclonedds"), ("fastdds", "fastdds", "fastdds"),
                                       ("mixed", "cyclonedds", "fastdds")]):
    rtt = round_trip(ping, pong, 81 + k)
    r = system_rate(dds, 85 + k)
    allowed = 1e6 / (2 * rtt["median_us"])
    rows.append({"dds": dds, "rtt_median_us": rtt["median_us"], "rtt_p99_us": rtt["p99_us"],
                 "allowed_steps_per_second": allowed, "steps_per_second": r["steps_per_second"],
                 "ratio": r["steps_per_second"] / allowed, "episodes": r["episodes"], "steps": r["steps"],
                 "missed_actions": r["missed_actions"]})
    print(f"{dds:11s} RTT {rtt['median_us']:6.1f} us (p99 {rtt['p99_us']:6.1f})  allowed {allowed:7.0f} steps/s  "
          f"achieved {r['steps_per_second']:7.0f}  ratio {r['steps_per_second'] / allowed:.2f}")

write_results("dds", "distributed loop over DDS (FindingTreat, 2 scouts, norm mode, loopback)", rows)
