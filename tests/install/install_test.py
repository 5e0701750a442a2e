#!/usr/bin/python3
"""`cmake --install` as another project sees it: into a scratch prefix, every installed
program answers --help and --version (exit 0, non-empty), and a small consumer project
(tests/install/consumer) finds the library with find_package(guidescout), builds
against it and evaluates a shipped model to the same mean as gs-eval in the build tree.

usage: install_test.py BUILD_DIR"""
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUILD = os.path.abspath(sys.argv[1])
PROGRAMS = ["gs-env-server", "gs-guide", "gs-scout", "gs-channel-proxy", "gs-eval", "gs-train", "gs-sweep",
            "gs-floor", "gsctl", "gs-record", "gs-replay", "gs-simulate", "gs-view"]


def run(cmd, **kw):
    out = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if out.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {out.returncode}:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}")
    return out.stdout


with tempfile.TemporaryDirectory() as work:
    prefix = os.path.join(work, "prefix")
    for component in ("runtime", "development"):
        run(["cmake", "--install", BUILD, "--prefix", prefix, "--component", component])
    installed = sorted(os.listdir(os.path.join(prefix, "bin")))
    assert installed == sorted(PROGRAMS), installed
    for program in PROGRAMS:
        path = os.path.join(prefix, "bin", program)
        helped = run([path, "--help"])
        assert helped.startswith("usage: "), f"{program} --help: {helped[:200]}"
        assert "--help" in helped and "--version" in helped, f"{program} --help names neither --help nor --version"
        version = run([path, "--version"]).strip()
        assert re.fullmatch(rf"{re.escape(program)} \(guidescout\) \d+\.\d+\.\d+", version), version
    print(f"install: {len(PROGRAMS)} programs answer --help and --version")

    consumer = os.path.join(work, "consumer")
    run(["cmake", "-S", os.path.join(HERE, "consumer"), "-B", consumer, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
         f"-DCMAKE_PREFIX_PATH={prefix}"])
    run(["cmake", "--build", consumer])
    model = os.path.join(ROOT, "models", "finding_treat")
    line = run([os.path.join(consumer, "consumer"), model]).strip()
    mean = float(re.search(r"mean steps ([\d.]+)", line).group(1))
    ref = os.path.join(work, "eval.json")
    run([os.path.join(BUILD, "bin", "gs-eval"), "--config", os.path.join(model, "config.yaml"), "--mode", "crc",
         "--p", "0.1", "--episodes", "50", "--threads", "1", "--json", ref])
    with open(ref) as f:
        expected = json.load(f)["rows"][0]["mean_steps"]
    assert abs(mean - expected) < 1e-4, (mean, expected)
    print(f"install: the consumer project built against the installed library: {line} (gs-eval: {expected:.4f})")
