#!/usr/bin/python3
"""System test: a rogue participant floods every topic with malformed samples while
the system runs. Every process drops and counts them (topic and field in its log),
nothing crashes or stalls, and the episodes are still exactly gs-eval's.

usage: rogue_input_test.py BIN_DIR DOMAIN [MODE]
"""
import os
import subprocess
import sys
import tempfile
import time

from harness import loopback_env, start_run

bin_dir, domain = sys.argv[1], sys.argv[2]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")  # the DDS of every process (CTest sets it per variant)
mode = sys.argv[3] if len(sys.argv) > 3 else "crc"
env = loopback_env()  # the rogue must discover the system as its processes do
run_dir = tempfile.mkdtemp(prefix="gs-rogue-")
system = start_run(["--episodes", "3000", "--p", "0.1", "--mode", mode, "--dds",
                    VENDOR, "--domain", domain,
                    "--run-dir", run_dir, "--bin-dir", bin_dir, "--timeout", "120", "--compare"])
time.sleep(1)
rogue = subprocess.run([os.path.join(bin_dir, "rogue_publisher"), "--dds", VENDOR, "--domain", domain,
                        "--seconds", "4"], env=env, capture_output=True, text=True, timeout=60)
print(rogue.stdout.strip(), rogue.stderr.strip())
assert rogue.returncode == 0
out, _ = system.communicate(timeout=150)
print(out[-1500:])
assert system.returncode == 0, "the run failed under rogue input"
assert "same episodes as gs-eval in one process: yes" in out
assert "missed actions          0" in out, "the rogue input made actions time out"
expected = {
    "guide": ["gs/world/state: fields", "gs/world/state: episode/step", "gs/link/copy_adjust: scout",
              "gs/link/copy_adjust: copies", "gs/link/copy_adjust: episode/step"],
    "channel_proxy": ["gs/link/tx: copies", "gs/link/tx: bit_length", "gs/channel/control: model",
                      "gs/channel/control: p"],
    "scout1": ["gs/link/rx/1: bits", "gs/link/rx/1: copies", "gs/episode/control: kind"]
    + (["gs/link/feedback/*: scout"] if mode == "belief" else []),
    "env_server": ["gs/scout/action: scout", "gs/scout/action: action"],
}
for process, kinds in expected.items():
    log = open(os.path.join(run_dir, f"{process}.log")).read()
    for kind in kinds:
        topic, field = kind.split(": ")
        assert f"dropped a sample on {topic}: {field}" in log, f"{process} did not log a drop of {kind}"
print("rogue input: OK")
