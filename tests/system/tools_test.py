#!/usr/bin/python3
"""System test: the command-line tools' documented behaviours, through their real
command lines (README, docs/RELIABILITY.md):
  gsctl frame encode/decode: exit 0 on a good frame, 1 when the check fails, 2 on bad input;
  gs-eval --plot writes an SVG, --channel picks the channel model, --no-escape the pure
    greedy policy (the loop escape fires only where that one loops: both give the same
    episodes wherever it never fires, and the escape shortens the ones that hit the cap);
  launch/run exits 130 on SIGINT, with every process stopped and the journal kept.

usage: tools_test.py BIN_DIR DOMAIN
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
tmp = tempfile.mkdtemp(prefix="gs-tools-")


def tool(name, *args):
    return subprocess.run([os.path.join(bin_dir, name), *map(str, args)], capture_output=True, text=True, timeout=120)


# gsctl frame: 0, 1, 2.
enc = tool("gsctl", "frame", "encode", "--scenario", "finding_treat", "--state", "0,0 1,2 3,4 2,2 4,4", "--reward", -5,
           "--check", "crc8")
assert enc.returncode == 0, enc.stderr
frame = enc.stdout.split()[-1]
assert frame == "0000000000000000" "0000000100000010" "0000001100000100" "0000001000000010" "0000010000000100" \
    "11111011" "01100101", frame  # one byte per coordinate, the reward, CRC-8 (docs/PROTOCOL.md)
ok = tool("gsctl", "frame", "decode", "--scenario", "finding_treat", frame)
assert ok.returncode == 0 and "crc8      pass" in ok.stdout, ok.stdout
flipped = frame[:20] + ("1" if frame[20] == "0" else "0") + frame[21:]
bad = tool("gsctl", "frame", "decode", "--scenario", "finding_treat", flipped)
assert bad.returncode == 1 and "crc8      FAIL" in bad.stdout, (bad.returncode, bad.stdout)
short = tool("gsctl", "frame", "decode", "--scenario", "finding_treat", "0101")
assert short.returncode == 2 and "4 bits given" in short.stderr, (short.returncode, short.stderr)
junk = tool("gsctl", "frame", "encode", "--scenario", "finding_treat", "--state", "0,0 9,9", "--reward", 0)
assert junk.returncode == 2 and junk.stderr.strip(), (junk.returncode, junk.stderr)
print("gsctl frame: exit 0 on a good frame, 1 on a failed check, 2 on bad input")

# gs-eval --plot, --channel, --no-escape.
config = os.path.join(ROOT, "models", "finding_treat", "config.yaml")
svg, js = os.path.join(tmp, "eval.svg"), os.path.join(tmp, "eval.json")
r = tool("gs-eval", "--config", config, "--mode", "crc", "--p", "0,0.2", "--episodes", 40, "--json", js, "--plot", svg)
assert r.returncode == 0, r.stderr
assert open(svg).read().lstrip().startswith("<svg") and "</svg>" in open(svg).read(), "no SVG plot written"
fading = os.path.join(tmp, "fading.json")
r = tool("gs-eval", "--config", config, "--mode", "noised", "--p", "0.2", "--channel", "fading", "--episodes", 40,
         "--json", fading)
assert r.returncode == 0, r.stderr
assert json.load(open(fading))["channel"]["model"] == "fading", open(fading).read()[:300]
bsc = json.load(open(js))["rows"][1]
assert json.load(open(js))["channel"]["model"] == "bsc"
assert abs(json.load(open(fading))["rows"][0]["bit_error_rate"] - 0.2) < 0.02, "fading's mean flip rate is not p"
runs = {}
for flags in ([], ["--no-escape"]):
    out = os.path.join(tmp, f"norm{len(flags)}.json")
    r = tool("gs-eval", "--config", config, "--mode", "norm", "--p", 0, "--episodes", 1000, "--json", out, *flags)
    assert r.returncode == 0, r.stderr
    runs[bool(flags)] = json.load(open(out))
    assert runs[bool(flags)]["escape_loops"] is (not flags)
escape, greedy = (runs[k]["rows"][0] for k in (False, True))
same = sum(a == b for a, b in zip(escape["episode_digests"], greedy["episode_digests"]))
looped = [e for e, s in enumerate(greedy["episode_steps"]) if s == 5000]
assert looped, "the pure greedy policy never loops on 1,000 episodes: the escape is untested"
assert same >= 1000 - len(looped) - 20, f"the escape changed {1000 - same} episodes, more than the loops ({len(looped)})"
assert all(escape["episode_steps"][e] < 5000 for e in looped), "the escape did not end a looping episode"
print(f"gs-eval: --plot wrote an SVG, --channel fading ran at BER {json.load(open(fading))['rows'][0]['bit_error_rate']:.3f}, "
      f"--no-escape loops in {len(looped)} of 1,000 episodes, the escape ends them all")

# launch/run: SIGINT -> 130, every process stopped, the journal kept.
run_dir = os.path.join(tmp, "run")
run = start_run(["--episodes", 1000000, "--p", 0.1, "--dds", "cyclonedds", "--domain", domain, "--run-dir", run_dir,
                 "--bin-dir", bin_dir, "--timeout", 120])
pids = read_pids(run, ["env_server", "guide", "channel_proxy", "scout1", "scout2"])
journal = os.path.join(run_dir, "journal.jsonl")
deadline = time.time() + 60
while time.time() < deadline and not (os.path.exists(journal) and sum(1 for _ in open(journal)) > 50):
    time.sleep(0.2)
run.send_signal(signal.SIGINT)
run.communicate(timeout=30)
assert run.returncode == 130, f"launch/run exited {run.returncode} on SIGINT"
alive = [n for n, pid in pids.items() if os.path.exists(f"/proc/{pid}") and
         open(f"/proc/{pid}/stat").read().split()[2] != "Z"]
assert not alive, f"still running after SIGINT: {alive}"
kept = sum(1 for _ in open(journal)) - 1
assert kept > 50, f"the journal kept {kept} episodes"
print(f"launch/run: SIGINT gave exit 130, every process stopped, {kept} episodes kept in the journal")
