#!/usr/bin/python3
"""Load: the distributed loop with 1, 2, 4 and 8 scouts on a FindingTreat 10x10 world
with as many treats, random actions (no model needed), CRC link at p = 0.1, Cyclone
DDS on loopback. For each: steps/s, actions that missed the step timeout (must be 0:
lockstep holds), and whether the episodes equal gs-eval's in one process.
Writes bench/results/load.json (atomically) and prints a table.

usage: bench/load_bench.py [BIN_DIR] [EPISODES]
"""
import json
import os
import subprocess
import sys
import tempfile


from results_file import write_results

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin")
EPISODES = sys.argv[2] if len(sys.argv) > 2 else "20"
base = open(os.path.join(ROOT, "configs", "finding_treat.yaml")).read()
rows = []
work = tempfile.mkdtemp(prefix="gs-load-")
for k, scouts in enumerate([1, 2, 4, 8]):
    config = os.path.join(work, f"ft10_{scouts}.yaml")
    text = base.replace("grid: 5 ", "grid: 10 ").replace("scouts: 2 ", f"scouts: {scouts} ")
    text = text.replace("items: 2 ", f"items: {scouts} ")
    open(config, "w").write(text)
    run_dir = os.path.join(work, f"run_{scouts}")
    out = subprocess.run([os.path.join(ROOT, "launch", "run"), "--config", config, "--mode", "random", "--episodes",
                          EPISODES, "--p", "0.1", "--dds", "cyclonedds", "--domain", str(95 + k), "--bin-dir", BIN,
                          "--run-dir", run_dir, "--timeout", "600", "--compare"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"load bench: {scouts} scouts failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    r = json.load(open(os.path.join(run_dir, "results.json")))
    same = "same episodes as gs-eval in one process: yes" in out.stdout
    rows.append({"scouts": scouts, "grid": 10, "items": scouts, "episodes": r["episodes"], "steps": r["steps"],
                 "steps_per_second": r["steps_per_second"], "missed_actions": r["missed_actions"],
                 "same_as_one_process": same})
    print(f"{scouts} scouts: {r['steps_per_second']:7.0f} steps/s over {r['steps']} steps, "
          f"{r['missed_actions']} missed actions, same episodes as gs-eval: {'yes' if same else 'NO'}")
write_results("load", "load: FindingTreat 10x10, M scouts and M treats, random actions, crc link p=0.1, Cyclone DDS", rows)
