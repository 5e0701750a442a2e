#!/usr/bin/python3
"""System test: gs-sweep --backend slurm on a one-node Slurm started for the test
(munged, slurmctld and slurmd in a temporary folder, on free ports; the recipe of
/work/shared/reference/slurm-facts.md). gs-sweep --quick submits its four grid points as
one array job, waits, and ranks them; the ranking (the order of the configurations,
their Norm figures, the top 3's CRC figures) must equal the local backend's, since
training is deterministic by seed. Also: sbatch refusing the job, and a grid point whose
training fails (a corrupt checkpoint to resume from), each a clear line and a non-zero
exit; a rerun on Slurm trains nothing. The daemons are stopped however the test ends.

Exits 77 (ctest: skipped) with the reason when Slurm cannot run here: not root, a
binary missing (apt-get install slurm-wlm munge), munged makes no socket, a daemon
exits, or the node is not idle within 30 s.

usage: slurm_sweep_test.py BIN_DIR
"""
import ctypes
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

from harness import ROOT

SKIP = 77
keep = False  # the temporary folder, after a failure: its logs and sweeps
bin_dir = sys.argv[1]
gs_sweep = os.path.join(bin_dir, "gs-sweep")
base = os.path.join(ROOT, "models", "finding_treat", "config.yaml")


def skip(why):
    print("SKIP: " + why, flush=True)
    sys.exit(SKIP)


if os.geteuid() != 0:
    skip("needs root (slurmd and the jobs run as root here)")
for b in ["munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo", "scontrol", "squeue", "scancel"]:
    if not shutil.which(b):
        skip(f"{b} not installed (apt-get install slurm-wlm munge)")

T = tempfile.mkdtemp(prefix="gs-slurm-")
os.chmod(T, 0o755)  # munged wants o+x on every folder above its socket
for d in ["munge", "state", "spool", "log"]:
    os.mkdir(os.path.join(T, d), 0o755)
daemons = []  # (name, Popen)
t_start = time.monotonic()


libc = ctypes.CDLL("libc.so.6", use_errno=True)


def die_with_parent():  # a killed test (ctest's timeout) takes its daemons along
    libc.prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG


def start(name, argv):
    log = open(os.path.join(T, "log", name + ".out"), "w")
    daemons.append((name, subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, preexec_fn=die_with_parent)))


def tail(name, n=5):
    try:
        return "".join(open(os.path.join(T, "log", name)).readlines()[-n:])
    except OSError:
        return ""


def alive():
    return all(p.poll() is None for _, p in daemons)


def stop_all():
    """scancel what is left while the daemons are up (else slurmstepd and its job outlive
    slurmd), then SIGTERM each daemon by pid. No Slurm client after that: one blocks ~9 s
    when slurmctld is gone."""
    if len(daemons) == 3 and alive():
        try:
            left = subprocess.run(["squeue", "-h", "-o", "%A"], capture_output=True, text=True, timeout=15).stdout.split()
            if left:
                subprocess.run(["scancel"] + sorted(set(left)), capture_output=True, timeout=15)
                time.sleep(1)
        except subprocess.TimeoutExpired:
            pass
    for _, p in daemons:
        if p.poll() is None:
            p.terminate()
    for _, p in daemons:
        try:
            p.wait(10)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
    daemons.clear()


def on_signal(signum, _frame):
    stop_all()
    sys.exit(128 + signum)


signal.signal(signal.SIGTERM, on_signal)
signal.signal(signal.SIGINT, on_signal)


def free_port(avoid=()):
    while True:
        with socket.socket() as s:
            s.bind(("", 0))
            port = s.getsockname()[1]
        if port not in avoid:
            return port


def start_slurm():
    key = os.path.join(T, "munge", "munge.key")
    sock = os.path.join(T, "munge", "munge.sock")
    r = subprocess.run(["mungekey", "-c", "-k", key], capture_output=True, text=True)
    if r.returncode != 0:
        skip("mungekey failed: " + (r.stderr or r.stdout).strip())
    os.chmod(key, 0o600)
    start("munged", ["munged", "-F", "--socket=" + sock, "--key-file=" + key,
                     "--log-file=" + os.path.join(T, "munge", "munged.log"),
                     "--pid-file=" + os.path.join(T, "munge", "munged.pid"),
                     "--seed-file=" + os.path.join(T, "munge", "munged.seed")])
    for _ in range(50):
        if os.path.exists(sock) or not alive():
            break
        time.sleep(0.1)
    if not os.path.exists(sock):
        skip("munged made no socket: " + tail("munged.out", 3).strip())
    ctld = free_port()
    slurmd = free_port((ctld,))
    conf = os.path.join(T, "slurm.conf")
    with open(conf, "w") as f:
        f.write(f"""ClusterName=gstest
SlurmctldHost=localhost
SlurmctldPort={ctld}
SlurmdPort={slurmd}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={sock}
StateSaveLocation={T}/state
SlurmdSpoolDir={T}/spool
SlurmctldLogFile={T}/log/slurmctld.log
SlurmdLogFile={T}/log/slurmd.log
SlurmctldPidFile={T}/slurmctld.pid
SlurmdPidFile={T}/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=node0 NodeAddr=127.0.0.1 CPUs={len(os.sched_getaffinity(0))} State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
""")
    os.environ["SLURM_CONF"] = conf  # every Slurm client, gs-sweep's included, reads it
    start("slurmctld", ["slurmctld", "-D", "-f", conf])
    start("slurmd", ["slurmd", "-D", "-N", "node0", "-f", conf])
    end = time.monotonic() + 30
    while time.monotonic() < end and alive():
        try:
            state = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True, text=True, timeout=10).stdout
        except subprocess.TimeoutExpired:
            state = ""
        if state.strip() == "idle":
            return
        time.sleep(0.2)
    dead = [name for name, p in daemons if p.poll() is not None]
    logs = "".join(f"--- {n}\n{tail(n + '.out')}" for n, _ in daemons)
    stop_all()
    skip(("exited: " + ", ".join(dead) if dead else "node0 not idle in 30 s") + "\n" + logs)


def sweep(out, *extra, timeout=240):
    cmd = [gs_sweep, "--config", base, "--out", out, "--quick", "--eval-episodes", "300"] + list(extra)
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        stdout, stderr = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.terminate()  # gs-sweep cancels its Slurm job on SIGTERM
        stdout, stderr = p.communicate(timeout=120)
        raise AssertionError(f"{' '.join(cmd)}: no end in {timeout} s\n{stdout[-1500:]}{stderr[-1500:]}")
    print(f"  {' '.join(extra) or 'local'} -> {os.path.basename(out)}: exit {p.returncode} in "
          f"{time.monotonic() - t0:.0f} s", flush=True)
    return p.returncode, stdout, stderr


def ranking(out):
    """What the ranking says: each configuration in rank order with its Norm figures, and
    the top 3 with their CRC figures (train_seconds differ from run to run)."""
    s = json.load(open(os.path.join(out, "sweep.json")))
    strip = lambda c: {k: v for k, v in c.items() if k != "train_seconds"}
    order = sorted(s["configs"], key=lambda c: (c["norm_mean_steps"], c["norm_capped"]))
    return [strip(c) for c in order], [strip(c) for c in s["top3"]]


try:
    start_slurm()
    print(f"one-node Slurm idle after {time.monotonic() - t_start:.1f} s", flush=True)

    # sbatch refuses the job: one line with sbatch's reason, a non-zero exit
    rc, out, err = sweep(os.path.join(T, "refused"), "--backend", "slurm", "--partition", "nosuch", "--episodes", "50")
    assert rc != 0 and "sbatch refused the array job" in err and "invalid partition" in err, err
    assert len(err.strip().splitlines()) == 1, "more than one line for a refused job:\n" + err

    # a grid point fails (gs-train cannot resume from a corrupt checkpoint): named with its log,
    # the others still ranked, a non-zero exit
    bad = "FindingTreat_0.001_32_10_0.01"
    fail_out = os.path.join(T, "fail")
    os.makedirs(os.path.join(fail_out, bad))
    open(os.path.join(fail_out, bad, "checkpoint.safetensors"), "w").write("not a checkpoint\n")
    rc, out, err = sweep(fail_out, "--backend", "slurm", "--episodes", "50")
    assert rc == 1, f"exit {rc}\n{out[-1500:]}{err[-1500:]}"
    lines = [l for l in err.splitlines() if "failed" in l]
    log = os.path.join(fail_out, bad, "train.log")
    assert len(lines) == 1 and f"grid point {bad} failed" in lines[0] and log in lines[0], err
    statuses = {c["name"]: c["status"] for c in json.load(open(os.path.join(fail_out, "sweep.json")))["configs"]}
    assert statuses[bad] == "failed" and sorted(statuses.values()).count("ok") == 3, statuses

    # the quick grid on Slurm and locally: the same ranking
    slurm_out, local_out = os.path.join(T, "slurm_sweep"), os.path.join(T, "local_sweep")
    rc, out, err = sweep(slurm_out, "--backend", "slurm")
    assert rc == 0, out[-1500:] + err[-1500:]
    assert "Slurm array job" in out and "4/4 done" in err and "ETA" in err, out[-800:] + err[-800:]
    rc, out_local, err_local = sweep(local_out)
    assert rc == 0, out_local[-1500:] + err_local[-1500:]
    on_slurm, local = ranking(slurm_out), ranking(local_out)
    assert len(on_slurm[0]) == 4 and all(c["status"] == "ok" for c in on_slurm[0]), on_slurm
    assert [c["name"] for c in on_slurm[0]] == [c["name"] for c in local[0]], "not the same order"
    assert on_slurm == local, f"the rankings differ:\nslurm {on_slurm}\nlocal {local}"
    for name in ["sweep.csv", "top3.svg"]:
        assert os.path.exists(os.path.join(slurm_out, name)), name

    # a rerun finds every grid point trained: no job, the same ranking
    rc, out, err = sweep(slurm_out, "--backend", "slurm")
    assert rc == 0 and "0 to train" in out and "Slurm array job" not in out, out[-800:] + err[-800:]
    assert ranking(slurm_out) == on_slurm
    print("gs-sweep --backend slurm: " + ", ".join(f"{c['name']} {c['norm_mean_steps']:.2f}" for c in on_slurm[0]))
    print(f"gs-sweep --backend slurm ranks as --backend local; a failed point and a refused job each named in one "
          f"line; in {time.monotonic() - t_start:.0f} s")
except BaseException as e:
    keep = not (isinstance(e, SystemExit) and e.code == SKIP)
    raise
finally:
    stop_all()
    if keep:
        print(f"(the test's Slurm, logs and sweeps are kept in {T})")
    else:
        shutil.rmtree(T, ignore_errors=True)
