#!/usr/bin/python3
"""System test: a scout killed (SIGKILL) mid-training under `launch/run --train
--restart` comes back on its own checkpoint and the run goes on to its last episode;
the model it ends with acts within 10% of an undisturbed one's (gs-train's, which
training over DDS gives bit for bit with no fault), by Norm over 1,000 evaluation
episodes in one process (gs-eval).

usage: train_restart_test.py BIN_DIR DOMAIN
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from harness import ROOT, read_pids, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")
CONFIG = os.path.join(ROOT, "tests", "system", "configs", "train_over_dds.yaml")
EPISODES, KILL_AT, EVERY = 5000, 2200, 500
work = tempfile.mkdtemp(prefix="gs-train-restart-")
run_dir, out, ref = (os.path.join(work, d) for d in ("run", "model", "gs-train"))


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def norm(model_dir):
    """Mean steps of the model's greedy policy over a noise-free link, 1,000 episodes."""
    path = os.path.join(work, os.path.basename(model_dir) + ".json")
    subprocess.run([os.path.join(bin_dir, "gs-eval"), "--config", os.path.join(model_dir, "config.yaml"), "--mode",
                    "norm", "--episodes", "1000", "--json", path], check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        return json.load(f)["rows"][0]["mean_steps"]


run = start_run(["--train", "--out", out, "--config", CONFIG, "--episodes", EPISODES, "--checkpoint-every", EVERY,
                 "--dds", VENDOR, "--domain", domain, "--run-dir", run_dir, "--bin-dir", bin_dir, "--restart",
                 "--timeout", "240"])
lines = []
pids = read_pids(run, ["scout2"], lines)
# The env server's progress (every 2 s) says how far the run is; kill past KILL_AT.
killed = False
for line in run.stdout:
    lines.append(line)
    if not killed and "steps/s, ETA" in line and int(line.split("episode ")[1].split("/")[0]) >= KILL_AT:
        os.kill(pids["scout2"], signal.SIGKILL)
        killed = True
        print(f"killed scout2 (pid {pids['scout2']}) at: {line.strip()}")
status = run.wait()
output = "".join(lines)
if status != 0:
    fail(f"launch/run exited {status}:\n{output}")
if not killed:
    fail(f"the run ended before episode {KILL_AT}:\n{output}")
if "scout2 died" not in output or "restarted" not in output:
    fail(f"launch/run did not restart scout2:\n{output}")
with open(os.path.join(run_dir, "scout2.log")) as f:
    scout_log = f.read()
if "learner resumed from its checkpoint at episode" not in scout_log:
    fail("the restarted scout 2 did not resume from its checkpoint:\n" + scout_log[-2000:])
resumed = int(scout_log.split("learner resumed from its checkpoint at episode ")[1].split()[0])
if not EVERY <= resumed <= EPISODES:
    fail(f"scout 2 resumed at episode {resumed}")
with open(os.path.join(run_dir, "results.json")) as f:
    results = json.load(f)
if results["episodes"] != EPISODES:
    fail(f"{results['episodes']} episodes of {EPISODES}")
subprocess.run([os.path.join(bin_dir, "gs-train"), "--config", CONFIG, "--episodes", str(EPISODES), "--out", ref],
               check=True, stdout=subprocess.DEVNULL)
disturbed, undisturbed = norm(out), norm(ref)
print(f"scout 2 resumed at episode {resumed}; Norm {disturbed:.3f} against {undisturbed:.3f} undisturbed")
if disturbed > 1.1 * undisturbed:
    fail(f"Norm {disturbed:.3f} is more than 10% above the undisturbed model's {undisturbed:.3f}")
print("PASS")
