#!/usr/bin/python3
"""System test: when a process dies mid-run, launch/run stops every other process,
shows the tail of the dead one's log and exits non-zero, leaving no process behind.

usage: process_death_test.py BIN_DIR DOMAIN
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

from harness import read_pids, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
run_dir = tempfile.mkdtemp(prefix="gs-death-")
system = start_run(["--episodes", "1000000", "--p", "0.1", "--dds", "cyclonedds", "--domain", domain, "--run-dir",
                    run_dir, "--bin-dir", bin_dir], stderr=subprocess.PIPE)
pids = read_pids(system, ["env_server", "guide", "channel_proxy", "scout1", "scout2"])
time.sleep(3)  # episodes are running
os.kill(pids["scout1"], signal.SIGKILL)
out, err = system.communicate(timeout=30)
print(err)
assert system.returncode == 1, f"launch/run exited {system.returncode}"
assert "scout1 died (exit status -9); stopping the rest" in err, err
assert "[gs-scout-1]" in err, "the tail of scout1's log is not shown"
for name, pid in pids.items():
    try:
        os.kill(pid, 0)
        raise AssertionError(f"{name} (pid {pid}) is still running")
    except ProcessLookupError:
        pass
print("process death: OK")
