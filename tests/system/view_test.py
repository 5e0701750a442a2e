#!/usr/bin/python3
"""System test: `launch/run --view PORT` serves the live view while the run goes on.
The npm package @foxglove/ws-protocol's client subscribes to the state and link
channels and decodes their messages; headless Chromium loads the page, sees the grid
with every scout, moves the noise control to p = 0.3 and sees every scout's BER on the
page follow, and `gsctl stats --watch` shows the same BER; the screenshot is written.
The page and the WebSocket answer on 127.0.0.1 only: from another address of this
host the connection is refused. Exit 77 (skipped, with the reason) without node, the
npm packages or Chromium.

usage: view_test.py BIN_DIR DOMAIN SCREENSHOT
"""
import os
import re
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

from harness import ROOT, read_pids, start_run

bin_dir, domain, screenshot = sys.argv[1], sys.argv[2], sys.argv[3]
VENDOR = os.environ.get("GS_TEST_VENDOR", "cyclonedds")
WEB = os.path.join(ROOT, "tests", "web")


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def node(script, *args):
    run = subprocess.run(["node", os.path.join(WEB, script)] + [str(a) for a in args], capture_output=True, text=True,
                         timeout=90)
    print(run.stdout + run.stderr)
    if run.returncode == 77:
        sys.exit(77)
    if run.returncode != 0:
        fail(f"{script} exited {run.returncode}")
    return run.stdout


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def other_address():
    """An address of this host that is not loopback, or None."""
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.connect(("10.255.255.255", 1))  # no packet is sent; it picks the outgoing interface
            address = s.getsockname()[0]
        return None if address.startswith("127.") else address
    except OSError:
        return None


if subprocess.run(["node", "--version"], capture_output=True).returncode != 0:
    print("SKIP: node not found")
    sys.exit(77)
port = free_port()
url = f"http://127.0.0.1:{port}/"
run_dir = tempfile.mkdtemp(prefix="gs-view-")
run = start_run(["--view", port, "--episodes", 10000000, "--mode", "crc", "--p", "0", "--dds", VENDOR,
                 "--domain", domain, "--run-dir", run_dir, "--bin-dir", bin_dir, "--timeout", "150"])
read_pids(run, ["view", "scout2"])
end = time.time() + 30
while True:
    try:
        page = urllib.request.urlopen(url, timeout=2).read().decode()
        break
    except OSError:
        if time.time() > end:
            fail(f"no page at {url}")
        time.sleep(0.2)
if "guidescout: live view" not in page:
    fail("the page is not gs-view's")

node("foxglove_view_client.mjs", f"ws://127.0.0.1:{port}/ws", 2, 2)
shown = node("view_page.cjs", url, 2, screenshot)
if not os.path.exists(screenshot):
    fail("no screenshot")

stats = subprocess.run([os.path.join(bin_dir, "gsctl"), "stats", "--watch", "--count", "3", "--every-ms", "1000",
                        "--domain", domain, "--dds", VENDOR], capture_output=True, text=True, timeout=60).stdout
print(stats)
rows = [line.split() for line in stats.splitlines() if re.match(r"^\s*[12]\s", line)]
last = {r[0]: float(r[-2]) for r in rows[-2:]}  # the last table's "BER now", a row per scout
if sorted(last) != ["1", "2"] or not all(0.25 < b < 0.35 for b in last.values()):
    fail(f"gsctl stats shows BER now {last}, not about 0.3")

address = other_address()
if address:
    try:
        urllib.request.urlopen(f"http://{address}:{port}/", timeout=3)
        fail(f"the page answered on {address}, not loopback")
    except OSError as e:
        print(f"from {address}: refused ({e})")
else:
    print("this host has no address but loopback: the refusal from another is not tried")
print("PASS")
