"""What the system tests share: where the repository is, and a launch/run started in
the background that is stopped (SIGTERM: it stops its processes) however the test
ends, with the pids it reports."""
import atexit
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tests/system/..
LAUNCH = os.path.join(ROOT, "launch", "run")


def loopback_env():
    """The DDS settings launch/run gives its processes (loopback discovery), for an
    outside participant that must find them."""
    env = dict(os.environ)
    env.setdefault("CYCLONEDDS_URI", "file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml"))
    env.setdefault("FASTRTPS_DEFAULT_PROFILES_FILE", os.path.join(ROOT, "launch", "dds", "fastdds_lo.xml"))
    return env


def start_run(args, stderr=subprocess.STDOUT, prefix=()):
    """launch/run ARGS in the background (after PREFIX: taskset ...), its output readable line by line."""
    run = subprocess.Popen(list(prefix) + [LAUNCH] + [str(a) for a in args], stdout=subprocess.PIPE, stderr=stderr,
                           text=True)
    atexit.register(lambda: run.poll() is None and (run.terminate(), run.wait(30)))
    return run


def pid_line(line):
    """(name, pid) from launch/run's "  NAME  VENDOR  pid N" (then maybe "(netns NS)",
    "(CPUs C)") or "  NAME  restarted  pid N"; None for any other line."""
    parts = line.split()
    if len(parts) >= 4 and line.startswith("  ") and "pid" in parts[2:-1]:
        return parts[0], int(parts[parts.index("pid", 2) + 1])
    return None


def read_pids(run, names, lines=None):
    """Reads launch/run's output until it has printed the pid of every one of names
    (pid_line); returns {name: pid}. Lines read go to `lines`."""
    pids = {}
    while not set(names) <= set(pids):
        line = run.stdout.readline()
        if not line:
            raise AssertionError(f"launch/run ended before it started {sorted(set(names) - set(pids))}")
        if lines is not None:
            lines.append(line)
        if found := pid_line(line):
            pids[found[0]] = found[1]
    return pids
