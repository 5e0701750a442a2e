#!/usr/bin/python3
"""System test: gs-sweep --quick through its command line. It trains its four
configurations, ranks them by Norm, evaluates the top three with CRC handling at every
p, and writes sweep.csv, sweep.json and top3.svg; run again, it finds every
configuration done and trains nothing, with the same ranking.

usage: sweep_test.py BIN_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

from harness import ROOT

bin_dir = sys.argv[1]
out = tempfile.mkdtemp(prefix="gs-sweep-")
cmd = [os.path.join(bin_dir, "gs-sweep"), "--config", os.path.join(ROOT, "models", "finding_treat", "config.yaml"),
       "--out", out, "--quick", "--eval-episodes", "300"]
first = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
assert first.returncode == 0, first.stdout[-1500:] + first.stderr[-1500:]
sweep = json.load(open(os.path.join(out, "sweep.json")))
configs = sweep["configs"]
assert len(configs) == 4 and all(c["status"] == "ok" for c in configs), configs
norms = sorted(c["norm_mean_steps"] for c in configs)
top3 = sweep["top3"]
assert [t["norm_mean_steps"] for t in top3] == norms[:3], "the top 3 are not the 3 best by Norm"
for t in top3:
    assert [r["p"] for r in t["crc"]] == [0, 0.001, 0.01, 0.1, 0.2, 0.3, 0.4], t["crc"]
    assert t["crc"][-1]["mean_steps"] > t["crc"][0]["mean_steps"], "p = 0.4 is no harder than p = 0?"
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
assert sorted(r["name"] for r in rows) == sorted(c["name"] for c in configs)
svg = open(os.path.join(out, "top3.svg")).read()
assert svg.lstrip().startswith("<svg") and all(t["name"] in svg for t in top3), "top3.svg lacks the top 3"
for c in configs:  # each configuration is a model folder of its own
    assert os.path.exists(os.path.join(out, c["name"], "scout1.safetensors")), c["name"]
again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
assert again.returncode == 0, again.stderr[-1500:]
assert "0 to train" in again.stdout, "a finished configuration was trained again:\n" + again.stdout[-800:]
assert [t["name"] for t in json.load(open(os.path.join(out, "sweep.json")))["top3"]] == [t["name"] for t in top3]
print(first.stdout.strip().splitlines()[-1])
print("gs-sweep: 4 trained, ranked, the top 3 evaluated at every p; a rerun trains nothing and ranks the same")
