#!/usr/bin/python3
"""System test: what a newcomer types works as the README says (issue 14).
  GS_DDS picks launch/run's vendor layout when no --dds is given (fastdds, mixed), and
    results.json names the layout and each process's vendor; launch/run counts every
    process it reports ready;
  gsctl stats finds a running system with only --domain and --dds, in a clean environment
    (no DDS profile variables), on both vendors, Fast DDS's slower discovery included, and
    --watch refreshes the table with each interval's bit error rate and frame rate, and
    gsctl ls lists every process (by program and pid) and who writes and reads each topic;
  a bad config stops launch/run with one line naming the file and line, exit 2, no traceback.

usage: conventions_test.py BIN_DIR FIRST_DOMAIN
"""
import json
import os
import subprocess
import sys
import tempfile
import time

from harness import LAUNCH, ROOT, read_pids, start_run

bin_dir, first_domain = sys.argv[1], int(sys.argv[2])
tmp = tempfile.mkdtemp(prefix="gs-conventions-")
clean_env = {k: v for k, v in os.environ.items()
             if k not in ("GS_DDS", "GS_DOMAIN", "CYCLONEDDS_URI", "FASTRTPS_DEFAULT_PROFILES_FILE")}


def launch(args, env, timeout=180):
    return subprocess.run([LAUNCH, *map(str, args)], capture_output=True, text=True, env=env, timeout=timeout)


# GS_DDS, and the layout in results.json.
for k, layout in enumerate(("fastdds", "mixed")):
    run_dir = os.path.join(tmp, f"run_{layout}")
    env = dict(clean_env, GS_DDS=layout, GS_DOMAIN=str(first_domain + k))
    r = launch(["--episodes", 5, "--p", 0.1, "--run-dir", run_dir, "--bin-dir", bin_dir, "--timeout", 120], env)
    assert r.returncode == 0, f"GS_DDS={layout}: exit {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    assert f"dds {layout}, domain {first_domain + k}" in r.stdout, r.stdout[:500]
    assert "all 5 processes ready" in r.stdout, r.stdout
    results = json.load(open(os.path.join(run_dir, "results.json")))
    assert results["dds"] == layout, results["dds"]
    vendors = set(results["processes"].values())
    assert vendors == ({"fastdds"} if layout == "fastdds" else {"fastdds", "cyclonedds"}), results["processes"]
    assert sorted(results["processes"]) == ["channel_proxy", "env_server", "guide", "scout1", "scout2"]
print("launch/run: GS_DDS=fastdds ran Fast DDS, GS_DDS=mixed both vendors; results.json names the layout")

# gsctl stats with the README's flags alone, on both vendors.
for k, vendor in enumerate(("fastdds", "cyclonedds")):
    domain = first_domain + 2 + k
    run = start_run(["--episodes", 1000000, "--p", 0.2, "--dds", vendor, "--domain", domain,
                     "--run-dir", os.path.join(tmp, f"stats_{vendor}"), "--bin-dir", bin_dir, "--timeout", 120])
    pids = read_pids(run, ["env_server", "guide", "channel_proxy", "scout1", "scout2"])
    time.sleep(2)
    started = time.time()
    stats = subprocess.run([os.path.join(bin_dir, "gsctl"), "stats", "--domain", str(domain), "--dds", vendor],
                           capture_output=True, text=True, env=clean_env, timeout=60)
    watch = subprocess.run([os.path.join(bin_dir, "gsctl"), "stats", "--domain", str(domain), "--dds", vendor, "--watch",
                            "--count", "3", "--every-ms", "500"], capture_output=True, text=True, env=clean_env,
                           timeout=60)
    # the domain from $GS_DOMAIN, as launch/run takes it
    ls = subprocess.run([os.path.join(bin_dir, "gsctl"), "ls", "--dds", vendor],
                        capture_output=True, text=True, env=dict(clean_env, GS_DOMAIN=str(domain)), timeout=60)
    run.terminate()
    run.wait(30)
    assert ls.returncode == 0, f"gsctl ls on {vendor}: exit {ls.returncode}: {ls.stderr}"
    programs = {"env_server": "gs-env-server", "guide": "gs-guide", "channel_proxy": "gs-channel-proxy",
                "scout1": "gs-scout", "scout2": "gs-scout"}
    for name, pid in pids.items():
        assert f"{programs[name]} pid {pid}" in ls.stdout, f"gsctl ls on {vendor} lacks {name}:\n{ls.stdout}"
    tx = ls.stdout.split("  gs/link/tx  ")[1].split("\n  gs/")[0]
    assert f"writers (1): gs-guide pid {pids['guide']}" in tx and \
        f"readers (1): gs-channel-proxy pid {pids['channel_proxy']}" in tx, tx
    actions = ls.stdout.split("  gs/scout/action  ")[1].split("\n  gs/")[0]
    assert "writers (2)" in actions and f"readers (1): gs-env-server pid {pids['env_server']}" in actions, actions
    print(f"gsctl ls on {vendor}: every process by name and pid, gs/link/tx guide -> proxy, actions 2 -> env server")
    assert stats.returncode == 0, f"gsctl stats on {vendor}: exit {stats.returncode}: {stats.stderr}"
    rows = [line.split() for line in stats.stdout.splitlines()[1:]]
    assert sorted(r[0] for r in rows) == ["1", "2"], stats.stdout
    ber = [float(r[5]) for r in rows]
    assert all(0.15 < b < 0.25 for b in ber), f"BER {ber} at p = 0.2"
    print(f"gsctl stats on {vendor}: both scouts heard in {time.time() - started:.1f} s, BER {ber}")
    assert watch.returncode == 0, f"gsctl stats --watch on {vendor}: exit {watch.returncode}: {watch.stderr}"
    tables = watch.stdout.split("gsctl stats --watch:")[1:]
    assert len(tables) == 3, watch.stdout
    for table in tables:  # scout ... V, BER now, frames/s: the last interval's rate and speed
        rows = [line.split() for line in table.splitlines()[2:] if line.strip()]
        assert sorted(r[0] for r in rows) == ["1", "2"], table
        assert all(0.1 < float(r[-2]) < 0.3 and float(r[-1]) > 0 for r in rows), table
    print(f"gsctl stats --watch on {vendor}: 3 tables, each with the interval's BER and frames/s")

# A bad config: one clear line, exit 2.
bad = os.path.join(tmp, "bad.yaml")
with open(bad, "w") as f:
    f.write("scenario: finding_treat\ngrid: 300\n")
r = launch(["--config", bad, "--episodes", 2, "--dds", "cyclonedds", "--domain", first_domain + 4,
            "--run-dir", os.path.join(tmp, "bad_run"), "--bin-dir", bin_dir, "--timeout", 60], clean_env)
assert r.returncode == 2, f"bad config: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
assert f"{bad}:2:" in r.stderr and "grid" in r.stderr, r.stderr
print(f"launch/run: a bad config ends in one line, exit 2: {r.stderr.strip()}")
