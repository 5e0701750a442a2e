#!/usr/bin/python3
"""Integration test: `gsctl noise` changes the channel of a running system.

Starts the whole system (launch/run, many episodes, p = 0), then steps the noise
0 -> 0.3 -> bursts at 0.2 -> erasures at 0.2 -> 0 with gsctl noise, and checks with gsctl stats that the
measured bit error rate and the scouts' check failures follow: none at 0, about 0.3
of the bits and most frames failing at 0.3, about 0.2 in Gilbert-Elliott bursts and
in erasures, and
no new flips once back at 0.

usage: noise_at_runtime_test.py BIN_DIR DOMAIN VENDOR [GSCTL_VENDOR]
  VENDOR: the run's layout (fastdds, cyclonedds or mixed); GSCTL_VENDOR: gsctl's (default VENDOR)
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

from harness import ROOT, read_pids  # noqa: E402
bin_dir, domain, layout = sys.argv[1], sys.argv[2], sys.argv[3]
vendor = sys.argv[4] if len(sys.argv) > 4 else layout  # gsctl's
gsctl = os.path.join(bin_dir, "gsctl")
env = dict(os.environ)
env["CYCLONEDDS_URI"] = "file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml")
env["FASTRTPS_DEFAULT_PROFILES_FILE"] = os.path.join(ROOT, "launch", "dds", "fastdds_lo.xml")


def stats():
    """{scout: {bits, flipped, ber, voted, failed, v}} (cumulative) from gsctl stats (2.5 s: Fast DDS
    discovers more slowly than Cyclone DDS)."""
    for attempt in range(3):  # a row is whole once both the proxy's and the scout's reports are in
        out = subprocess.run([gsctl, "stats", "--domain", domain, "--dds", vendor, "--listen-ms", "2500"],
                             env=env, capture_output=True, text=True, timeout=30)
        assert out.returncode == 0, out.stderr
        rows = {}
        for line in out.stdout.splitlines()[1:]:
            f = line.split()
            if len(f) != 10:
                continue
            # scout channel frames bits flipped BER voted failed failed% V
            rows[int(f[0])] = {"bits": int(f[3]), "flipped": int(f[4]), "ber": float(f[5]), "voted": int(f[6]),
                               "failed": int(f[7]), "v": int(f[9])}
        if set(rows) == {1, 2}:
            break
    assert set(rows) == {1, 2}, f"stats from scouts {sorted(rows)}, not from both:\n{out.stdout}"
    for s, r in rows.items():  # the BER column is the counts' ratio (as printed, to its digits)
        assert r["bits"] == 0 or abs(r["ber"] - r["flipped"] / r["bits"]) < 5e-4, f"scout {s}: BER {r['ber']} for {r}"
    return rows, out.stdout


def noise(p, *model):
    out = subprocess.run([gsctl, "noise", "--p", str(p), *model, "--domain", domain, "--dds", vendor],
                         env=env, capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    print(out.stdout.strip())


run_dir = tempfile.mkdtemp(prefix="gs-noise-")
system = subprocess.Popen([os.path.join(ROOT, "launch", "run"), "--episodes", "100000", "--p", "0", "--mode", "crc",
                           "--dds", layout, "--domain", domain, "--run-dir", run_dir, "--bin-dir", bin_dir,
                           "--restart", "--restart-delay", "1"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
proxy_pid = read_pids(system, ["channel_proxy"])["channel_proxy"]
try:
    while "ready; running" not in (line := system.stdout.readline()):  # discovery: Fast DDS takes longer
        assert line, "launch/run ended before the run started"
    time.sleep(2)  # the first episodes
    base, text = stats()
    print(text)
    assert all(r["flipped"] == 0 and r["failed"] == 0 for r in base.values()), "bits flipped at p = 0"
    assert all(r["v"] == 5 for r in base.values()), "V moved from its start (5) at p = 0"

    def window(settle):
        """Each scout's counts over 1.5 s, after `settle` seconds."""
        time.sleep(settle)
        a, _ = stats()
        time.sleep(1.5)
        b, text = stats()
        print(text)
        return {s: {k: b[s][k] - a[s][k] for k in b[s]} for s in b}

    def expect_rate(delta, low, high, what):
        for s, d in delta.items():
            rate = d["flipped"] / max(1, d["bits"])
            assert d["bits"] > 10000 and low < rate < high, f"scout {s}: {rate:.3f} of {d['bits']} bits changed, {what}"

    def switch(p, logged, low, high, *model):
        """Switch the channel, check the proxy logged it, and return each scout's
        counts over 1.5 s once it is in force, after checking the rate of changed bits."""
        noise(p, *model)
        delta = window(2)
        expect_rate(delta, low, high, logged)
        log = open(os.path.join(run_dir, "channel_proxy.log")).read()
        assert re.search(r"channel " + re.escape(logged) + r" in force from episode \d+ step \d+", log), \
            f"the proxy did not log {logged}"
        return delta

    for s, d in switch(0.3, "bsc(p=0.3)", 0.27, 0.33).items():
        assert d["voted"] > 0 and d["failed"] > 0.5 * d["voted"], \
            f"scout {s}: {d['failed']} of {d['voted']} frames failed the CRC at p = 0.3"
    after, _ = stats()  # most frames fail: the adaptive V has grown to the paper's cap
    assert all(r["v"] == 10 for r in after.values()), f"V at p = 0.3: {[r['v'] for r in after.values()]}, not 10"
    # A restarted proxy takes the last command back from the run's channel_state file.
    os.kill(proxy_pid, signal.SIGKILL)
    deadline = time.time() + 20
    log = os.path.join(run_dir, "channel_proxy.log")
    while time.time() < deadline and open(log).read().count("bsc(p=0.3) in force") < 2:
        time.sleep(0.2)
    assert open(log).read().count("bsc(p=0.3) in force") >= 2, "the restarted proxy did not take p = 0.3 back"
    expect_rate(window(1), 0.27, 0.33, "after the proxy's restart at p = 0.3")
    # Another model at runtime: Gilbert-Elliott bursts at a mean rate of 0.2.
    switch(0.2, "gilbert_elliott(p=0.2,burst=32)", 0.15, 0.25, "--model", "gilbert_elliott", "--burst", "32")
    # Erasures: the proxy marks the bits it erases and the scouts vote around them.
    switch(0.2, "erasure(p=0.2)", 0.18, 0.22, "--model", "erasure")

    noise(0)
    for s, d in window(1.5).items():
        assert d["bits"] > 0, "no traffic after switching back"
        assert d["flipped"] == 0, "bits still flipping at p = 0"
        assert d["failed"] == 0, "frames still failing the CRC at p = 0"
    print("noise at runtime: OK")
finally:
    system.terminate()
    try:
        system.wait(20)
    except subprocess.TimeoutExpired:
        system.kill()
    print(system.stdout.read()[-2000:])
