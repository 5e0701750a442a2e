#!/usr/bin/python3
"""The distributed loop's speed against what DDS allows, for each vendor and mixed.

For each of cyclonedds, fastdds and mixed: the median round trip of a ping-pong
between two processes (dds_pingpong), and the step rate of the whole system
(launch/run, FindingTreat, norm mode: one copy, p = 0, so the link costs nothing and
the loop is all DDS), as the kernel places the processes and as launch/run --pin
does (a row "pinned": true; on a machine without a measured layout it is the same).
A lockstep step is four one-way hops, two round trips, so DDS
allows 1 / (2 x RTT) steps per second; the ratio is achieved / allowed.
Writes bench/results/dds.json (atomically) and prints a table.

The machine's figures drift between runs (shared cores: the round trip alone swings
from 45 to 70 us within minutes), so each round measures the round trip just before
and just after its loop and takes their mean as that loop's allowance; a row's ratio
is the median of its rounds' ratios, each a loop beside the round trips around it.
The vendors take turns round by round, so each row spans the same stretch of time.

usage: bench/dds_bench.py [BIN_DIR] [EPISODES] [ROUNDS]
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


def system_rate(dds, domain, pin):
    run_dir = os.path.join("/tmp", f"gs-dds-bench-{dds}")
    subprocess.run([os.path.join(ROOT, "launch", "run"), "--mode", "norm", "--episodes", EPISODES, "--dds", dds,
                    "--domain", str(domain), "--bin-dir", BIN, "--run-dir", run_dir, "--timeout", "300", "--fresh"]
                   + (["--pin"] if pin else []), check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(run_dir, "results.json")) as f:
        return json.load(f)


ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 5


def measure_round(dds, ping, pong, pin, k):
    before = round_trip(ping, pong, 81 + k)
    result = system_rate(dds, 88 + k, pin)
    after = round_trip(ping, pong, 81 + k)
    rtt = (before["median_us"] + after["median_us"]) / 2
    p99 = (before["p99_us"] + after["p99_us"]) / 2
    rate = result["steps_per_second"]
    return {"rtt_median_us": rtt, "rtt_p99_us": p99, "steps_per_second": rate, "ratio": rate * 2 * rtt / 1e6,
            "result": result}


# (the run's --dds, the ping's vendor, the pong's)
PAIRS = [("cyclonedds", "cyclonedds", "cyclonedds"), ("fastdds", "fastdds", "fastdds"),
         ("mixed", "cyclonedds", "fastdds")]
ROWS = [(dds, ping, pong, pin) for pin in (False, True) for dds, ping, pong in PAIRS]


def label(dds, pin):
    return dds + (" --pin" if pin else "")


# Round by round, each row in turn: a busy spell of the host falls on every row alike,
# not on whichever row was being measured then.
rounds_of = {label(dds, pin): [] for dds, _, _, pin in ROWS}
started = time.monotonic()
for n in range(ROUNDS):
    for k, (dds, ping, pong, pin) in enumerate(ROWS):
        r = measure_round(dds, ping, pong, pin, k)
        rounds_of[label(dds, pin)].append(r)
        done = n * len(ROWS) + k + 1
        left = (time.monotonic() - started) / done * (ROUNDS * len(ROWS) - done)
        print(f"round {n + 1}/{ROUNDS} {label(dds, pin)}: RTT {r['rtt_median_us']:.1f} us, "
              f"{r['steps_per_second']:.0f} steps/s, ratio {r['ratio']:.2f} | ETA {left:.0f} s", file=sys.stderr,
              flush=True)

rows = []
for dds, _, _, pin in ROWS:
    rounds = rounds_of[label(dds, pin)]
    rtt = statistics.median(r["rtt_median_us"] for r in rounds)
    rate = statistics.median(r["steps_per_second"] for r in rounds)
    ratio = statistics.median(r["ratio"] for r in rounds)
    r = rounds[0]["result"]
    rows.append({"dds": dds, "pinned": pin, "rtt_median_us": rtt,
                 "rtt_p99_us": statistics.median(x["rtt_p99_us"] for x in rounds),
                 "allowed_steps_per_second": 1e6 / (2 * rtt), "steps_per_second": rate, "ratio": ratio,
                 "rounds": ROUNDS, "rtt_median_us_each": [x["rtt_median_us"] for x in rounds],
                 "steps_per_second_each": [x["steps_per_second"] for x in rounds],
                 "ratio_each": [round(x["ratio"], 3) for x in rounds], "episodes": r["episodes"], "steps": r["steps"],
                 "missed_actions": sum(x["result"]["missed_actions"] for x in rounds)})
    each = lambda key, fmt: ", ".join(fmt.format(x[key]) for x in rounds)
    print(f"{label(dds, pin):17s} RTT {rtt:6.1f} us (each {each('rtt_median_us', '{:.1f}')})  "
          f"achieved {rate:7.0f} steps/s "
          f"(each {each('steps_per_second', '{:.0f}')})  ratio {ratio:.2f} (each {each('ratio', '{:.2f}')})")

write_results("dds", "distributed loop over DDS (FindingTreat, 2 scouts, norm mode, loopback)", rows)
