#!/usr/bin/python3
"""Runs a command and passes only if it exits 0 AND its output matches every pattern.

CTest's PASS_REGULAR_EXPRESSION alone ignores the exit status (a run that printed
"missed actions 0" and then failed its comparison would pass), so system tests
judge by both through this.

usage: expect_run.py REGEX [REGEX ...] -- COMMAND [ARG ...]
"""
import re
import subprocess
import sys


def main():
    if "--" not in sys.argv:
        print(__doc__, file=sys.stderr)
        return 2
    split = sys.argv.index("--")
    patterns, command = sys.argv[1:split], sys.argv[split + 1:]
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sys.stdout.write(run.stdout)
    if run.returncode != 0:
        print(f"expect_run: {command[0]} exited {run.returncode}", file=sys.stderr)
        return 1
    missing = [p for p in patterns if not re.search(p, run.stdout, re.MULTILINE)]
    for p in missing:
        print(f"expect_run: the output never matched {p!r}", file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
