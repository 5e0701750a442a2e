#!/usr/bin/python3
"""System test: a forged SHUTDOWN (an outside participant of its own, no --secure)
is refused: every process but the env server takes episode control from the writer
of the env server's START only, so the guide, the proxy and the scouts drop the
outsider's SHUTDOWN, count it and run on, and the run ends as gs-eval's would.
Then a scout stopped by SIGTERM (it exits cleanly, status 0) while the env server
still runs: launch/run takes any early exit as a death, names the process and exits
non-zero within seconds instead of waiting for ever.

usage: forged_shutdown_test.py BIN_DIR DOMAIN VENDOR
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

from harness import loopback_env, read_pids, start_run

bin_dir, domain, vendor = sys.argv[1], sys.argv[2], sys.argv[3]


def started_run(run_dir, episodes, extra=()):
    run = start_run(["--episodes", episodes, "--p", 0.1, "--dds", vendor, "--domain", domain, "--run-dir", run_dir,
                     "--bin-dir", bin_dir, "--timeout", 120, *extra])
    lines = []
    pids = read_pids(run, ["env_server", "guide", "channel_proxy", "scout1", "scout2"], lines)
    while "running" not in lines[-1]:
        line = run.stdout.readline()
        assert line, "launch/run ended before the run started:\n" + "".join(lines)
        lines.append(line)
    return run, pids, lines


# The forged SHUTDOWN, refused.
run_dir = tempfile.mkdtemp(prefix="gs-forged-")
# Long enough that the rogue speaks (3 s, after discovery) while the run goes on: Cyclone
# DDS runs about 4,000 steps/s here, Fast DDS about 1,000.
run, pids, lines = started_run(run_dir, 20000 if vendor == "cyclonedds" else 6000, ["--compare"])
time.sleep(1)
assert run.poll() is None, "the run ended before the forged SHUTDOWN"
rogue = subprocess.run([os.path.join(bin_dir, "rogue_publisher"), "--dds", vendor, "--domain", domain,
                        "--seconds", "3", "--forge-shutdown"], env=loopback_env(), capture_output=True, text=True,
                       timeout=60)
assert rogue.returncode == 0 and "forged SHUTDOWNs" in rogue.stdout, f"the rogue did not run: {rogue.stdout}"
assert run.poll() is None, "the run stopped on the forged SHUTDOWN"
out, _ = run.communicate(timeout=120)
out = "".join(lines) + out
print(out[-1000:])
assert run.returncode == 0, f"launch/run exited {run.returncode} after a forged SHUTDOWN"
assert "same episodes as gs-eval in one process: yes" in out
# The guide and the proxy hear the run's start and end on gs/run/control, the scouts
# the episodes on gs/episode/control: the rogue forged both.
for name, topic in (("guide", "gs/run/control"), ("channel_proxy", "gs/run/control"),
                    ("scout1", "gs/episode/control"), ("scout2", "gs/episode/control")):
    with open(os.path.join(run_dir, f"{name}.log")) as f:
        log = f.read()
    assert f"dropped a sample on {topic}: writer: a SHUTDOWN not from the env server's writer" in log, \
        f"{name} did not refuse the forged SHUTDOWN on {topic}"
print("a forged SHUTDOWN: refused and counted by every process, the run ran to its end, gs-eval's episodes")

# A clean early exit is a death for launch/run.
run, pids, lines = started_run(tempfile.mkdtemp(prefix="gs-early-"), 1000000)
os.kill(pids["scout2"], signal.SIGTERM)
stopped = time.time()
try:
    out, _ = run.communicate(timeout=30)
except subprocess.TimeoutExpired:
    raise AssertionError("launch/run still waits 30 s after a scout left the run")
out = "".join(lines) + out
assert run.returncode not in (0, None), f"launch/run exited {run.returncode} after scout2 left"
assert "scout2 died (exit status 0)" in out, "launch/run did not name the process that left the run"
print(f"launch/run stopped {time.time() - stopped:.1f} s after scout2 exited cleanly, exit status {run.returncode}")
