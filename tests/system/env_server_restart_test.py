#!/usr/bin/python3
"""System test: the env server killed (SIGKILL) mid-run; launch/run, started again
on the same run folder, goes on from the env server's journal. No finished episode
is redone or lost: the journal ends with every episode once, in order, and the
results are exactly gs-eval's (norm mode, so no link state carries across episodes).

usage: env_server_restart_test.py BIN_DIR DOMAIN
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from harness import LAUNCH, read_pids, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")  # the DDS of every process (CTest sets it per variant)
run_dir = tempfile.mkdtemp(prefix="gs-restart-")
episodes = 4000
args = ["--mode", "norm", "--episodes", episodes, "--dds", VENDOR, "--domain", domain, "--run-dir", run_dir,
        "--bin-dir", bin_dir, "--timeout", "120"]
first = start_run(args, stderr=subprocess.PIPE)
pid = read_pids(first, ["env_server"])["env_server"]
journal = os.path.join(run_dir, "journal.jsonl")
deadline = time.time() + 30
while time.time() < deadline:  # wait until some episodes are journaled
    if os.path.exists(journal) and sum(1 for _ in open(journal)) > 200:
        break
    time.sleep(0.05)
os.kill(pid, signal.SIGKILL)
first.communicate(timeout=30)
assert first.returncode == 1, f"launch/run exited {first.returncode} after the env server died"
done = sum(1 for _ in open(journal)) - 1
assert 0 < done < episodes, f"{done} episodes journaled before the kill"
print(f"env server killed after {done} journaled episodes")

second = subprocess.run([LAUNCH] + [str(a) for a in args] + ["--compare"], capture_output=True, text=True, timeout=150)
print(second.stdout[-800:], second.stderr[-800:])
assert second.returncode == 0
assert f"holds a journal of {done} finished episodes" in second.stdout
assert "same episodes as gs-eval in one process: yes" in second.stdout
records = [json.loads(line) for line in open(journal).readlines()[1:]]
assert [r["episode"] for r in records] == list(range(episodes)), "an episode was redone or lost"
print("env server restart: OK")
