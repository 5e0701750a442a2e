#!/usr/bin/python3
"""record_replay_test.py BIN_DIR DOMAIN: launch/run --record, read by @mcap/core, replayed.

1. A run (Cyclone DDS, crc mode, 300 episodes) with --record writes an MCAP file.
2. The npm package @mcap/core reads it (tests/web/mcap_summary.mjs, both its indexed
   and its stream reader): one channel per topic, each with its gs.wire.* JSON Schema
   and JSON messages; message counts equal to what the run published (results.json:
   a state and a frame per step, a noisy frame per scout and step, an action and a
   copy-adjust per scout and step; READY, START/NEXT/END and SHUTDOWN); log times increasing.
3. On DOMAIN + 1, fresh gs-scout processes of the same config and mode take the
   recording's noisy frames and episode control from gs-replay, and their actions
   (recorded by gs-record) are the recorded ones, sample for sample.
4. gs-replay refuses a truncated and a corrupt copy with exit status 2 and a message
   naming the record and its offset.
Exit 77 (skipped) when node or the npm package is missing, with the reason."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import LAUNCH, ROOT, loopback_env  # noqa: E402

SKIP = 77
WEB = os.path.join(ROOT, "tests", "web")
CONFIG = os.path.join(ROOT, "models", "finding_treat", "config.yaml")
EPISODES = 300


def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def check(ok, message):
    if not ok:
        print(f"FAIL: {message}")
        sys.exit(1)


def summary(path, dump=""):
    """@mcap/core's view of a recording (mcap_summary.mjs)."""
    cmd = ["node", os.path.join(WEB, "mcap_summary.mjs"), path] + (["--dump", dump] if dump else [])
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    if out.returncode == SKIP:
        skip(out.stdout.strip())
    check(out.returncode == 0, f"mcap_summary.mjs exited {out.returncode}: {out.stdout[-400:]}{out.stderr[-800:]}")
    return json.loads(out.stdout)


def actions(s):
    return sorted((m["episode"], m["step"], m["scout"], m["action"]) for m in s["topics"]["gs/scout/action"]["messages"])


def expected_counts(results, scouts):
    steps, episodes = results["steps"], results["episodes"]
    counts = {"gs/world/state": steps, "gs/link/tx": steps, "gs/scout/action": steps * scouts,
              "gs/link/copy_adjust": steps * scouts, "gs/channel/control": 0,
              # READY from the guide, the proxy and each scout; START, a NEXT between two
              # episodes, END; SHUTDOWN
              "gs/episode/control": scouts + 2 + 1 + (episodes - 1) + 1 + 1,
              "gs/run/control": 2}  # the run's START and SHUTDOWN, for the guide and the proxy
    for i in range(1, scouts + 1):
        counts[f"gs/link/rx/{i}"] = steps
        counts[f"gs/link/feedback/{i}"] = 0  # crc scouts do not exchange feedback
    return counts


def record_run(bin_dir, domain, work):
    recording = os.path.join(work, "run.mcap")
    start = time.time()
    run = subprocess.run([LAUNCH, "--scenario", "finding_treat", "--mode", "crc", "--p", "0.1", "--episodes",
                          str(EPISODES), "--dds", "cyclonedds", "--domain", str(domain), "--bin-dir", bin_dir,
                          "--run-dir", os.path.join(work, "run"), "--record", recording, "--timeout", "60", "--fresh"],
                         capture_output=True, text=True, timeout=90)
    print(run.stdout[-1200:])
    check(run.returncode == 0, f"launch/run --record exited {run.returncode}: {run.stderr[-1500:]}")
    check("recording               " + recording in run.stdout, "launch/run did not name the recording")
    print(f"run with --record: {time.time() - start:.1f} s")
    with open(os.path.join(work, "run", "results.json")) as f:
        return recording, json.load(f)


def check_recording(recording, results):
    s = summary(recording, "gs/scout/action")
    check(s["agree"], "the indexed and stream readers disagree with the summary's counts")
    want = expected_counts(results, 2)
    got = {topic: t["count"] for topic, t in s["topics"].items()}
    extra = set(got) - set(want) - {"gs/channel/stats", "gs/scout/stats", "gs/run/stats", "gs/view/world", "gs/view/scout"}
    check(not extra and set(want) <= set(got), f"channels {sorted(got)}, expected one per topic {sorted(want)}")
    for topic, n in want.items():
        check(got[topic] == n, f"{topic}: {got[topic]} messages recorded, the run published {n}")
    for topic, t in s["topics"].items():
        check(t["schema"].startswith("gs.wire.") and t["schemaEncoding"] == "jsonschema" and t["messageEncoding"] == "json",
              f"{topic}: schema {t['schema']} ({t['schemaEncoding']}), messages {t['messageEncoding']}")
        check(t["increasing"], f"{topic}: log times go back")
    print(f"recording: {len(got)} channels, {sum(got.values())} messages, counts as published "
          f"({results['steps']} steps, {results['episodes']} episodes)")
    return s


def replay_into_fresh_scouts(bin_dir, domain, work, recording, recorded):
    env = loopback_env()
    logs = {name: open(os.path.join(work, f"replay_{name}.log"), "w") for name in ("record", "scout1", "scout2", "replay")}
    out, ready = os.path.join(work, "replayed.mcap"), os.path.join(work, "recorder.ready")
    common = ["--config", CONFIG, "--mode", "crc", "--domain", str(domain), "--dds", "cyclonedds"]
    # gs-replay plays the env server and the proxy; the ready file says gs-record has matched
    # every scout's writers (a scout's action before that match would be lost to it).
    procs = {"record": subprocess.Popen([os.path.join(bin_dir, "gs-record"), "--out", out, "--ready-file", ready,
                                         "--later", "env_server,guide,channel_proxy"] + common,
                                        stdout=logs["record"], stderr=subprocess.STDOUT, env=env)}
    for i in (1, 2):
        procs[f"scout{i}"] = subprocess.Popen([os.path.join(bin_dir, "gs-scout"), "--id", str(i), "--p", "0.1"] + common,
                                              stdout=logs[f"scout{i}"], stderr=subprocess.STDOUT, env=env)
    try:
        # The scouts wait for gs-replay's writers (their proxy and env server) and queue what
        # comes before; gs-replay waits for their readers.
        deadline = time.time() + 30
        while not os.path.exists(ready):
            check(time.time() < deadline and procs["record"].poll() is None,
                  "gs-record did not match both scouts' writers in 30 s")
            time.sleep(0.05)
        replay = subprocess.run([os.path.join(bin_dir, "gs-replay"), recording, "--topics",
                                 "gs/link/rx/1,gs/link/rx/2,gs/episode/control",
                                 # each scout and gs-record read the frames; both scouts and gs-record the control
                                 "--readers", "gs/link/rx/1=2,gs/link/rx/2=2,gs/episode/control=3",
                                 # paced by the scouts' actions: open loop, a scout descheduled
                                 # on a loaded machine would lose frames to its reader's queue
                                 "--lockstep", "--fast", "--domain", str(domain),
                                 "--dds", "cyclonedds"], stdout=logs["replay"], stderr=subprocess.STDOUT, env=env,
                                timeout=60)
        check(replay.returncode == 0, f"gs-replay exited {replay.returncode}")
        # The replayed SHUTDOWN stops the scouts and gs-record.
        for name, p in procs.items():
            check(p.wait(20) == 0, f"{name} exited {p.returncode} after the replay")
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.kill()
                p.wait()
    again = actions(summary(out, "gs/scout/action"))
    before = actions(recorded)
    first = next((i for i, (a, b) in enumerate(zip(before, again)) if a != b), None)
    check(len(again) == len(before) and first is None,
          f"replayed scouts gave {len(again)} actions, the run {len(before)}; first difference at "
          f"{before[first] if first is not None else '-'} vs {again[first] if first is not None else '-'}")
    print(f"replay: fresh scouts gave the recorded {len(again)} actions")


def bad_input(bin_dir, work, recording):
    with open(recording, "rb") as f:
        whole = f.read()
    cut, corrupt = os.path.join(work, "cut.mcap"), os.path.join(work, "corrupt.mcap")
    with open(cut, "wb") as f:
        f.write(whole[: len(whole) // 2])
    body = bytearray(whole)
    body[len(body) // 3] ^= 0x5A  # inside a chunk's records: its CRC no longer matches
    with open(corrupt, "wb") as f:
        f.write(body)
    for path in (cut, corrupt):
        r = subprocess.run([os.path.join(bin_dir, "gs-replay"), path, "--wait-ms", "0"], capture_output=True, text=True,
                           timeout=30)
        check(r.returncode == 2 and path in r.stderr and "at offset" in r.stderr,
              f"gs-replay {path}: exit {r.returncode}, {r.stderr.strip()!r}")
        print(f"bad input: {r.stderr.strip()}")


def main():
    bin_dir, domain = sys.argv[1], int(sys.argv[2])
    if not shutil.which("node"):
        skip("node is not installed (scripts/install-deps.sh installs it)")
    if not os.path.exists(os.path.join(WEB, "node_modules", "@mcap", "core")):
        skip("@mcap/core is not installed: run 'npm ci' in tests/web (scripts/install-deps.sh does)")
    work = tempfile.mkdtemp(prefix="gs_record_")
    recording, results = record_run(bin_dir, domain, work)
    recorded = check_recording(recording, results)
    start = time.time()
    replay_into_fresh_scouts(bin_dir, domain + 1, work, recording, recorded)
    print(f"replay: {time.time() - start:.1f} s")
    bad_input(bin_dir, work, recording)
    shutil.rmtree(work)
    print("PASS")


if __name__ == "__main__":
    main()
