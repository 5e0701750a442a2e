#!/usr/bin/python3
"""System test: scout 2, then the channel proxy, then the guide are killed (SIGKILL)
mid-run under `launch/run --restart`, which brings each back after 3 s. While scout 2
is gone the env server says it is missing and from which step, and its actions are
STAY (and counted) until it is back. While the proxy or the guide is gone no frame
comes: the scouts take the frames as lost after 1.5 s and act on their recoverer,
so the lockstep goes on, and when frames come again they act on them. The run
finishes every episode. In mode belief the living scouts stop waiting for a dead
peer's lock after one timeout, the restarted one syncs anew, and the team's mean
stays near Norm.

usage: restart_test.py BIN_DIR DOMAIN [MODE [EPISODES]]
"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

from harness import ROOT, pid_line, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")  # the DDS of every process (CTest sets it per variant)
mode = sys.argv[3] if len(sys.argv) > 3 else "crc"
episodes = int(sys.argv[4]) if len(sys.argv) > 4 else 30000
run_dir = tempfile.mkdtemp(prefix="gs-restart-")
run = start_run(["--episodes", episodes, "--p", "0.1", "--mode", mode, "--dds", VENDOR, "--domain", domain,
                 "--run-dir", run_dir, "--bin-dir", bin_dir, "--restart", "--restart-delay", "3", "--timeout", "150"])
lines = []
pids = {}


def read_until(pattern, timeout=30):
    end = time.time() + timeout
    while time.time() < end:
        line = run.stdout.readline()
        if not line:
            break
        lines.append(line)
        if found := pid_line(line):
            pids[found[0]] = found[1]
        if re.search(pattern, line):
            return
    raise AssertionError(f"no '{pattern}' in launch/run's output:\n" + "".join(lines))


def env_log():
    return open(os.path.join(run_dir, "env_server.log")).read()


def wait_log(pattern, count, timeout=30, log="env_server"):
    end = time.time() + timeout
    text = ""
    while time.time() < end:
        text = open(os.path.join(run_dir, f"{log}.log")).read()
        if len(re.findall(pattern, text)) >= count:
            return
        time.sleep(0.1)
    raise AssertionError(f"{log} log lacks {count} x '{pattern}':\n" + text[-3000:])


read_until("ready; running")
time.sleep(1)
os.kill(pids["scout2"], signal.SIGKILL)
read_until("scout2 +restarted")
wait_log(r"scout 2 missing at episode \d+ step \d+", 1)
wait_log(r"scout 2 back at episode", 1)
# The guide, too, waited once for the dead scout's copy-adjust signal, then sent on.
wait_log(r"no copy-adjust signal from scout 2 in \d+ ms; not waiting for it", 1, log="guide")
os.kill(pids["channel_proxy"], signal.SIGKILL)
read_until("channel_proxy +restarted")
wait_log(r"no frame for episode \d+ step \d+ in 1500 ms: acting on erasures", 1, log="scout1")
wait_log(r"frames again from episode", 1, log="scout1")
os.kill(pids["guide"], signal.SIGKILL)
read_until("guide +restarted")
wait_log(r"acting on erasures", 2, log="scout1")
wait_log(r"frames again from episode", 2, log="scout1")
out, _ = run.communicate(timeout=120)
lines.append(out)
print("".join(lines)[-1500:])
assert run.returncode == 0, "the run did not finish"
results = json.load(open(os.path.join(run_dir, "results.json")))
assert results["episodes"] == episodes
assert results["missed_actions"] > 0, "the outages cost no action?"
# Against the same episodes in one process: the outages may change the episodes they
# touch, not the run. Belief holds no state across episodes, and the paper's V, which
# does, is kept by the guide (--copies-state): a restarted guide goes on with the
# team's V (started again at 5 it could leave the run at 7 for good, 12,410 episodes
# played otherwise and the mean 6 % up), so only episodes near the three outages may
# differ from gs-eval's.
reference = os.path.join(run_dir, "gs-eval.json")
subprocess.run([os.path.join(bin_dir, "gs-eval"), "--config", os.path.join(ROOT, "models", "finding_treat", "config.yaml"),
                "--mode", mode, "--p", "0.1", "--episodes", str(episodes), "--seed", str(results["seed"]),
                "--json", reference], check=True, capture_output=True)
expected = json.load(open(reference))["rows"][0]
changed = sum(a != b for a, b in zip(expected["episode_digests"], results["episode_digests"]))
print(f"mean {results['mean_steps']:.3f} over DDS, {expected['mean_steps']:.3f} in one process (± {expected['ci95']:.3f}); "
      f"{changed} of {episodes} episodes played otherwise")
# Measured with the V kept, on the 2-core machine: belief 2-3 episodes, crc 14-47 in
# eight runs (47 in a fresh-clone CI), against 4,350 or 12,410 in crc with a guide that restarted at V = 5.
limit = 30 if mode == "belief" else 100
assert changed <= limit, f"{changed} episodes changed by three outages"
# The steps the outages added are their own (a step with a scout missing counts at
# least one missed action), and a changed episode resyncs within a few steps.
extra = sum(results["episode_steps"]) - sum(expected["episode_steps"])
assert extra <= results["missed_actions"] + 10 * changed, \
    f"{extra} steps more than in one process, for {results['missed_actions']} missed actions"
print("restarts: OK,", results["missed_actions"], "actions became STAY during the outages")
