#!/usr/bin/python3
"""The docs as a reader meets them: the README's Python snippets run as written (on
Debian's python3-torch and the build tree's guidescout module), and every plot the
project makes (docs/evaluation/*.svg, each model's curve.svg, docs/*.svg) is shown in
some doc.

usage: docs_test.py BUILD_DIR"""
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = sys.argv[1]
with open(os.path.join(ROOT, "README.md")) as f:
    readme = f.read()

snippets = re.findall(r"```python\n(.*?)```", readme, re.S)
assert snippets, "the README has no Python snippet"
for code in snippets:
    env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
    run = subprocess.run(["/usr/bin/python3", "-c", code], cwd=ROOT, env=env, capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, f"README snippet failed:\n{code}\n{run.stderr[-2000:]}"
print(f"README: {len(snippets)} Python snippets run as written")

docs = ""
for path in glob.glob(os.path.join(ROOT, "docs", "*.md")) + [os.path.join(ROOT, "README.md")]:
    with open(path) as f:
        docs += f.read()
plots = glob.glob(os.path.join(ROOT, "docs", "**", "*.svg"), recursive=True)
plots += glob.glob(os.path.join(ROOT, "models", "*", "curve.svg"))
# A doc names a plot by its path from docs/ (an image link there) or from the root.
missing = [os.path.relpath(p, ROOT) for p in plots
           if not any(ref in docs for ref in (os.path.relpath(p, os.path.join(ROOT, "docs")), os.path.relpath(p, ROOT)))]
assert not missing, f"plots no doc shows: {missing}"
print(f"docs: all {len(plots)} plots are shown")
