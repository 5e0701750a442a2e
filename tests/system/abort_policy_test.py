#!/usr/bin/python3
"""System test: with `--on-missing abort`, a scout killed mid-run makes the env server
end the episode in progress, marked aborted (in the journal and the results), and the
run goes on with the next episodes once `--restart` has brought the scout back.

usage: abort_policy_test.py BIN_DIR DOMAIN
"""
import json
import os
import signal
import sys
import tempfile
import time

from harness import read_pids, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")  # the DDS of every process (CTest sets it per variant)
run_dir = tempfile.mkdtemp(prefix="gs-abort-")
episodes = 15000
run = start_run(["--episodes", episodes, "--mode", "norm", "--dds", VENDOR, "--domain", domain, "--run-dir",
                 run_dir, "--bin-dir", bin_dir, "--restart", "--restart-delay", "3", "--on-missing", "abort",
                 "--timeout", "120"])
pid = read_pids(run, ["scout2"])["scout2"]
time.sleep(2)
os.kill(pid, signal.SIGKILL)
out, _ = run.communicate(timeout=150)
print(out[-1200:])
assert run.returncode == 0, "the run did not finish"
results = json.load(open(os.path.join(run_dir, "results.json")))
assert results["episodes"] == episodes and results["aborted"] == 1, f"{results['aborted']} aborts for one outage"
journal = [json.loads(line) for line in open(os.path.join(run_dir, "journal.jsonl")).readlines()[1:]]
assert sum(r["aborted"] for r in journal) == results["aborted"]
assert "the episode is aborted" in open(os.path.join(run_dir, "env_server.log")).read()
print("abort policy: OK,", results["aborted"], "episode(s) aborted")
