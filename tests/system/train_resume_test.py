#!/usr/bin/python3
"""System test: gs-train through its command line. Ctrl-C (SIGINT) mid-run leaves a
checkpoint and says how to go on; --resume finishes the run; the weights equal an
uninterrupted run's byte for byte (training is deterministic by seed).

usage: train_resume_test.py BIN_DIR
"""
import filecmp
import os
import signal
import subprocess
import sys
import tempfile
import time

from harness import ROOT

bin_dir = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="gs-train-")
config = os.path.join(tmp, "config.yaml")
base = open(os.path.join(ROOT, "models", "finding_treat", "config.yaml")).read()
open(config, "w").write(base.replace("episodes: 100000", "episodes: 4000", 1))
assert "episodes: 4000" in open(config).read()
train = os.path.join(bin_dir, "gs-train")

whole = os.path.join(tmp, "whole")
subprocess.run([train, "--config", config, "--out", whole], check=True, capture_output=True, timeout=600)

cut = os.path.join(tmp, "cut")
run = subprocess.Popen([train, "--config", config, "--out", cut], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
# Its first line comes once its signal handler is in place (loading LibTorch alone can
# take seconds on a busy machine; a SIGINT before then would just kill it).
first = run.stdout.readline()
assert first.startswith("gs-train: "), f"gs-train began with {first!r}"
time.sleep(2)
assert run.poll() is None, "the run ended before the interrupt: make it longer"
run.send_signal(signal.SIGINT)
out, _ = run.communicate(timeout=120)
out = first + out
assert run.returncode == 130, f"exit {run.returncode} after SIGINT (130 expected):\n{out[-800:]}"
assert "interrupted at episode" in out and "--resume" in out, out[-800:]
assert os.path.exists(os.path.join(cut, "checkpoint.safetensors")), "no checkpoint after SIGINT"
done = subprocess.run([train, "--config", config, "--out", cut, "--resume"], capture_output=True, text=True,
                      timeout=600)
assert done.returncode == 0 and "resumed from" in done.stdout, done.stdout[-800:] + done.stderr[-800:]
assert not os.path.exists(os.path.join(cut, "checkpoint.safetensors")), "the checkpoint outlived the finished run"
for name in ("scout1.safetensors", "scout2.safetensors"):
    assert filecmp.cmp(os.path.join(whole, name), os.path.join(cut, name), shallow=False), \
        f"{name}: the interrupted and resumed run differs from the uninterrupted one"
print(out.strip().splitlines()[-1])
print("gs-train: SIGINT left a checkpoint, --resume finished the run, the weights are the uninterrupted run's")
