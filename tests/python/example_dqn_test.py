#!/usr/bin/python3
"""examples/python/dqn.py end to end, shortened: it trains, saves a model folder that
gs-eval reads, and the Norm it prints is gs-eval's on the same episodes (the full
run's Norm <= 4.0 is in docs/PYTHON.md; here a short run must beat random play).

usage: example_dqn_test.py BIN_DIR"""
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = sys.argv[1]
EPISODES = 200

with tempfile.TemporaryDirectory() as work:
    out = os.path.join(work, "model")
    run = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "examples", "python", "dqn.py"), "--steps", "60000",
                          "--eval-episodes", str(EPISODES), "--out", out], capture_output=True, text=True, timeout=240)
    print(run.stdout[-1500:], run.stderr[-1500:])
    assert run.returncode == 0, f"dqn.py exited {run.returncode}"
    assert re.search(r"dqn: [\d,]+/60,000 env steps, [\d,]+ steps/s, ETA \d+s", run.stdout), "no progress lines"
    norm = float(re.search(r"dqn: Norm ([\d.]+) ±", run.stdout).group(1))
    evaluated = os.path.join(work, "eval.json")
    subprocess.run([os.path.join(BIN, "gs-eval"), "--config", os.path.join(out, "config.yaml"), "--mode", "norm,random",
                    "--p", "0", "--episodes", str(EPISODES), "--json", evaluated], check=True, capture_output=True)
    with open(evaluated) as f:
        rows = {r["mode"]: r for r in json.load(f)["rows"]}
    assert abs(rows["norm"]["mean_steps"] - norm) < 0.005, (norm, rows["norm"]["mean_steps"])
    assert norm < rows["random"]["mean_steps"] / 2, f"Norm {norm} after a short run, random {rows['random']['mean_steps']}"
print("example dqn: ok")
