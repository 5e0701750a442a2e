#!/usr/bin/python3
"""System test: where launch/run puts the processes on the CPUs (launch/placement.py).

The 2-CPU layout exactly (the guide and the proxy on one CPU, the env server on the
other, the scouts alternating from the env server's side); a CPU list as taskset
writes it, and what is wrong with a bad one; a launch file's processes.<name>.cpus
over --pin's layout; no layout for another CPU count, said. Then launch/run --pin on
two CPUs of this machine: every thread of every process (the DDS vendors' too) is
confined to its CPU, and the run gives gs-eval's episodes. Skips (77) on a machine
that lets this process use fewer than two CPUs.

usage: placement_test.py BIN_DIR DOMAIN
"""
import os
import subprocess
import sys
import tempfile

from harness import LAUNCH, ROOT, read_pids, start_run

sys.path.insert(0, os.path.join(ROOT, "launch"))
import placement  # noqa: E402

bin_dir, domain = sys.argv[1], sys.argv[2]


def check(cond, message):
    if not cond:
        print("FAIL:", message)
        sys.exit(1)


def refused(text, allowed):
    try:
        placement.parse_cpus(text, allowed)
    except ValueError as e:
        return str(e)
    return None


# A CPU list, and what is wrong with a bad one.
check(placement.parse_cpus("0-1,3", [0, 1, 2, 3]) == {0, 1, 3}, "0-1,3 is CPUs 0, 1 and 3")
check(placement.parse_cpus(1, [0, 1]) == {1}, "a YAML integer is one CPU")
check(refused("3-1", [0, 1, 2, 3]) == "'3-1': the range 3-1 runs backwards", refused("3-1", [0, 1, 2, 3]))
check(refused("0,a", [0, 1]) == "'0,a' is not a CPU list (such as 1, 0-3 or 0,2)", refused("0,a", [0, 1]))
check(refused("0-2", [0, 1]) == "'0-2': CPU 2 is not one this run may use (0,1)", refused("0-2", [0, 1]))

# The measured layout, on whichever two CPUs the run may use.
names = ["env_server", "guide", "channel_proxy", "scout1", "scout2", "scout3"]
want = {"env_server": {5}, "guide": {2}, "channel_proxy": {2}, "scout1": {5}, "scout2": {2}, "scout3": {5}}
check(placement.measured_layout(names, [2, 5]) == want, f"the 2-CPU layout: {placement.measured_layout(names, [2, 5])}")
check(placement.measured_layout(names, [0, 1, 2]) is None, "no layout was measured for 3 CPUs")
layout, note = placement.plan(names, {"scout2": {5}}, True, [2, 5])
check(layout["scout2"] == {5} and layout["guide"] == {2} and note is None, "a launch file's cpus wins over --pin's")
layout, note = placement.plan(names, {"guide": {1}}, True, [0, 1, 2, 3])
check(layout == {"guide": {1}} and "no layout was measured for 4 CPUs" in note, f"4 CPUs: {layout}, {note}")
check(placement.plan(names, {}, False, [0, 1]) == ({}, None), "without --pin or cpus nothing is pinned")
print("placement: the layout, CPU lists and their errors as documented")

# A bad cpus entry in a launch file: exit 2, naming the process and the key.
work = tempfile.mkdtemp(prefix="gs-placement-")
launch_file = os.path.join(work, "bad.yaml")
with open(launch_file, "w") as f:
    f.write(f"config: {ROOT}/models/finding_treat/config.yaml\nprocesses:\n  scout1: {{cpus: 7-3}}\n")
bad = subprocess.run([LAUNCH, "--launch", launch_file, "--bin-dir", bin_dir, "--run-dir", work], capture_output=True,
                     text=True, timeout=60)
check(bad.returncode == 2 and "processes.scout1.cpus: '7-3': the range 7-3 runs backwards" in bad.stderr
      and f"{launch_file}:3: " in bad.stderr,
      f"a bad cpus entry: exit {bad.returncode}, {bad.stderr.strip()}")
print("a bad processes.scout1.cpus: exit 2, named with its file and line")

allowed = placement.allowed_cpus()
if len(allowed) < 2:
    print(f"SKIP: this process may use {len(allowed)} CPU; the pinned run needs two")
    sys.exit(77)
two = allowed[:2]
# launch/run --pin on two CPUs: taskset gives it (and so the layout) exactly those.
run = start_run(["--mode", "norm", "--episodes", 20000, "--dds", "cyclonedds", "--domain", domain, "--bin-dir", bin_dir,
                 "--run-dir", os.path.join(work, "run"), "--fresh", "--pin", "--compare", "--timeout", 150],
                prefix=["taskset", "-c", placement.format_cpus(two)])
lines = []
pids = read_pids(run, ["env_server", "guide", "channel_proxy", "scout1", "scout2"], lines)
while "running" not in lines[-1]:
    line = run.stdout.readline()
    check(line, "launch/run ended before the run started:\n" + "".join(lines))
    lines.append(line)
expected = placement.measured_layout(list(pids), two)
for name, pid in pids.items():
    # Every thread, the vendor's receive and event threads too: they inherit the mask.
    tasks = os.listdir(f"/proc/{pid}/task")
    masks = {tuple(sorted(os.sched_getaffinity(int(t)))) for t in tasks}
    check(masks == {tuple(sorted(expected[name]))}, f"{name}: its {len(tasks)} threads may run on {masks}, "
          f"not only {sorted(expected[name])}")
    check(f"(CPUs {placement.format_cpus(expected[name])})" in "".join(lines), f"launch/run did not say {name}'s CPUs")
out, _ = run.communicate(timeout=150)
check(run.returncode == 0, f"launch/run --pin exited {run.returncode}:\n{''.join(lines)}{out[-1500:]}")
check("same episodes as gs-eval in one process: yes" in out, "the pinned run's episodes are not gs-eval's")
print(f"launch/run --pin on CPUs {placement.format_cpus(two)}: every thread where the layout says, gs-eval's episodes")
