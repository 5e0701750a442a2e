#!/usr/bin/python3
"""Training over DDS against training in one process: the report's 100,000-episode
FindingTreat run (bench/configs/finding_treat_train.yaml: the shipped model's config,
learners' seeds one way), by gs-train and by launch/run --train over one vendor
layout, timed from the command's start to its end, and whether every scout's network
is the same, byte for byte. Run it alone: the DDS loop's rate follows any other load.
Writes bench/results/train_dds.json (atomically) and prints a line per run.

usage: bench/train_dds_bench.py [BIN_DIR] [EPISODES] [DDS]
"""
import json
import os
import subprocess
import sys
import time

from results_file import ROOT, write_results

BIN = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin")
EPISODES = sys.argv[2] if len(sys.argv) > 2 else "100000"
DDS = sys.argv[3] if len(sys.argv) > 3 else "cyclonedds"
CONFIG = os.path.join(ROOT, "bench", "configs", "finding_treat_train.yaml")
WORK = "/tmp/gs-train-dds-bench"


def timed(cmd):
    start = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.monotonic() - start


def networks(folder):
    return [open(os.path.join(folder, f"scout{i}.safetensors"), "rb").read() for i in (1, 2)]


os.makedirs(WORK, exist_ok=True)
one = os.path.join(WORK, "gs-train")
seconds_one = timed([os.path.join(BIN, "gs-train"), "--config", CONFIG, "--out", one, "--episodes", EPISODES])
print(f"gs-train: {EPISODES} episodes in {seconds_one:.1f} s")
many = os.path.join(WORK, "dds")
seconds_many = timed([os.path.join(ROOT, "launch", "run"), "--train", "--out", many, "--config", CONFIG,
                      "--episodes", EPISODES, "--dds", DDS, "--domain", "91", "--bin-dir", BIN,
                      "--run-dir", os.path.join(WORK, "run"), "--timeout", "3000"])
with open(os.path.join(WORK, "run", "results.json")) as f:
    run = json.load(f)
same = networks(one) == networks(many)
print(f"launch/run --train ({DDS}): {EPISODES} episodes in {seconds_many:.1f} s "
      f"({run['steps_per_second']:.0f} steps/s while running); {seconds_many / seconds_one:.2f}x gs-train; "
      f"same networks: {'yes' if same else 'NO'}")
write_results("train_dds", "training over DDS against gs-train (FindingTreat, the report's run, one thread each)", [
    {"name": "gs-train, one process", "episodes": int(EPISODES), "seconds": seconds_one},
    {"name": f"launch/run --train, {DDS}", "episodes": int(EPISODES), "seconds": seconds_many, "steps": run["steps"],
     "steps_per_second_running": run["steps_per_second"], "missed_actions": run["missed_actions"],
     "ratio_to_gs_train": seconds_many / seconds_one, "same_networks_as_gs_train": same,
     "goal": "<= 600 s and <= 4x gs-train"}])
sys.exit(0 if same else 1)
