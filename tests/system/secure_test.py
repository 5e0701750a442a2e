#!/usr/bin/python3
"""System test: DDS Security, on one vendor (cyclonedds or fastdds). Without it, a forged SHUTDOWN from any
participant stops the scouts, and the channel statistics cross loopback in clear
text. With `launch/run --secure` (a CA, one identity and permissions file per
process): neither a participant without an identity nor one signed by another CA
gets a sample accepted (the forged SHUTDOWNs change nothing and every episode is
gs-eval's), and no clear text of a payload is seen on the wire.

usage: secure_test.py BIN_DIR DOMAIN VENDOR
"""
import os
import socket
import subprocess
import sys
import tempfile
import time

from harness import ROOT  # noqa: E402
sys.path.insert(0, os.path.join(ROOT, "launch", "security"))
from security_config import fastdds_profile, write_fragment  # noqa: E402

bin_dir, domain, vendor = sys.argv[1], sys.argv[2], sys.argv[3]
# Reading packets off loopback (to look for clear text) needs root; without it only
# that check is skipped, said so, and the rest of the test runs.
CAN_SNIFF = os.geteuid() == 0
if not CAN_SNIFF:
    print("skipping the clear-text checks only: reading packets off loopback needs root")
cyclone_lo = "file://" + os.path.join(ROOT, "launch", "dds", "cyclone_lo.xml")
fast_lo = os.path.join(ROOT, "launch", "dds", "fastdds_lo.xml")
SEED = 0x1234ABCD5678EF90
M64 = (1 << 64) - 1


def mix64(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def policy_seed(seed):
    """gs/base/rng.h's: what every START and END carries, 8 bytes to look for on the wire."""
    h = mix64(0x706F6C ^ mix64((seed + 0x9E3779B97F4A7C15) & M64))
    return h ^ mix64(h)


MARKER = policy_seed(SEED).to_bytes(8, "little")


def sniff(seconds):
    """Every packet on loopback for a while (root: an AF_PACKET socket); None without root."""
    if not CAN_SNIFF:
        return None
    s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
    s.bind(("lo", 0))
    s.settimeout(0.2)
    data, end = [], time.time() + seconds
    while time.time() < end:
        try:
            data.append(s.recv(65535))
        except socket.timeout:
            pass
    return b"".join(data)


def start(run_dir, episodes, secure):
    cmd = [os.path.join(ROOT, "launch", "run"), "--episodes", str(episodes), "--p", "0.1", "--dds", vendor,
           "--domain", domain, "--run-dir", run_dir, "--bin-dir", bin_dir, "--timeout", "120", "--seed", str(SEED)]
    return subprocess.Popen(cmd + (["--secure", "--compare"] if secure else []), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


def rogue(identity=None):
    """A forged SHUTDOWN from a participant with no identity, or with the identity
    `identity` = (pki folder, name)."""
    env = dict(os.environ, CYCLONEDDS_URI=cyclone_lo, FASTRTPS_DEFAULT_PROFILES_FILE=fast_lo)
    if identity and vendor == "cyclonedds":
        env["CYCLONEDDS_URI"] += ",file://" + write_fragment(*identity)
    elif identity:
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = fastdds_profile(*identity, fast_lo)
    r = subprocess.run([os.path.join(bin_dir, "rogue_publisher"), "--dds", vendor, "--domain", domain,
                        "--seconds", "3", "--forge-shutdown"], env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "forged SHUTDOWNs" in r.stdout, f"the rogue did not run: {r.stdout} {r.stderr}"
    return r


# Without security: the payload is in clear text and the forged SHUTDOWN reaches every
# process (which refuses it: it is not from the env server's writer, node/control_gate.h).
plain_dir = tempfile.mkdtemp(prefix="gs-plain-")
plain = start(plain_dir, 1000000, secure=False)
time.sleep(3)
wire = sniff(1.5)
assert wire is None or MARKER in wire, "the check itself is broken: no clear text seen without security"
assert plain.poll() is None, "the plain run ended before the rogue's SHUTDOWN: the test would prove nothing"
print(rogue().stdout.strip())
time.sleep(1)
scout_log = open(os.path.join(plain_dir, "scout1.log")).read()
plain.terminate()
plain.communicate(timeout=30)
assert "gs/episode/control: writer: a SHUTDOWN not from the env server's writer" in scout_log, \
    "without security the forged SHUTDOWN should have reached scout 1 (and been refused there)"
print("plain: clear text on the wire, the forged SHUTDOWN delivered (and refused by the control gate)")

# With security.
secure_dir = tempfile.mkdtemp(prefix="gs-secure-")
episodes = 12000 if vendor == "cyclonedds" else 4000  # long enough to outlast both rogues (secure Fast: ~800 steps/s)
run = start(secure_dir, episodes, secure=True)
time.sleep(4)
wire = sniff(1.5)
assert wire is None or MARKER not in wire, "a payload crossed the wire in clear text under --secure"
# Each rogue must speak while the secure run is still going, or it proves nothing.
assert run.poll() is None, "the secure run ended before the first rogue's SHUTDOWN"
print(rogue().stdout.strip())  # no identity at all
other_ca = tempfile.mkdtemp(prefix="gs-other-ca-")
subprocess.run([os.path.join(ROOT, "launch", "security", "make-pki"), other_ca, "1", "rogue-ca"], check=True,
               stdout=subprocess.DEVNULL)
assert run.poll() is None, "the secure run ended before the second rogue's SHUTDOWN"
print(rogue((other_ca, "env_server")).stdout.strip())  # another CA's identity
assert run.poll() is None, "the secure run ended while the second rogue spoke: it may have been obeyed"
out, _ = run.communicate(timeout=150)
print(out[-700:])
assert run.returncode == 0, "the secure run failed"
assert "same episodes as gs-eval in one process: yes" in out, "the secure run's episodes changed"
scout_log = open(os.path.join(secure_dir, "scout1.log")).read()
assert scout_log.count("stopped:") == 1 and f"episode {episodes}/{episodes}" in open(
    os.path.join(secure_dir, "env_server.log")).read(), "a forged SHUTDOWN got in"
print("secure: no clear text, no sample from an unauthenticated or foreign-CA participant accepted")
