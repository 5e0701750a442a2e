#!/usr/bin/python3
"""System test: a forged SHUTDOWN (an outside participant, no --secure) makes the
guide, the proxy and the scouts exit cleanly while the env server waits for them.
launch/run must take that as a death: it stops the run, names the process and exits
non-zero, within seconds, instead of waiting for ever.

usage: forged_shutdown_test.py BIN_DIR DOMAIN VENDOR
"""
import os
import subprocess
import sys
import tempfile
import time

from harness import loopback_env, read_pids, start_run

bin_dir, domain, vendor = sys.argv[1], sys.argv[2], sys.argv[3]
run_dir = tempfile.mkdtemp(prefix="gs-forged-")
run = start_run(["--episodes", 1000000, "--p", 0.1, "--dds", vendor, "--domain", domain, "--run-dir", run_dir,
                 "--bin-dir", bin_dir, "--timeout", 120])
lines = []
read_pids(run, ["env_server", "guide", "channel_proxy", "scout1", "scout2"], lines)
while "running" not in lines[-1]:
    line = run.stdout.readline()
    assert line, "launch/run ended before the run started:\n" + "".join(lines)
    lines.append(line)
time.sleep(1)
assert run.poll() is None, "the run ended before the forged SHUTDOWN"
rogue = subprocess.run([os.path.join(bin_dir, "rogue_publisher"), "--dds", vendor, "--domain", domain,
                        "--seconds", "3", "--forge-shutdown"], env=loopback_env(), capture_output=True, text=True,
                       timeout=60)
assert rogue.returncode == 0 and "forged SHUTDOWNs" in rogue.stdout, f"the rogue did not run: {rogue.stdout}"
sent = time.time()
try:
    out, _ = run.communicate(timeout=30)
except subprocess.TimeoutExpired:
    raise AssertionError("launch/run still waits 30 s after a forged SHUTDOWN stopped its processes")
out = "".join(lines) + out
print(out[-1200:])
assert run.returncode not in (0, None), f"launch/run exited {run.returncode} after its processes were stopped"
assert " died (exit status 0)" in out, "launch/run did not name the process that left the run"
print(f"launch/run stopped {time.time() - sent:.1f} s after the forged SHUTDOWN, exit status {run.returncode}")
