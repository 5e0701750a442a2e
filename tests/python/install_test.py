#!/usr/bin/python3
"""`cmake --install` puts the package (the extension, its Python files and the shipped
models) where python3 finds it: installed to a scratch prefix, it imports from there,
outside the source and build trees, and plays a shipped model.

usage: install_test.py BIN_DIR"""
import os
import subprocess
import sys
import sysconfig
import tempfile

BUILD = os.path.dirname(os.path.abspath(sys.argv[1]))

with tempfile.TemporaryDirectory() as prefix:
    subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix, "--component", "python"], check=True,
                   capture_output=True)
    site = os.path.join(prefix, "lib", f"python{sys.version_info.major}.{sys.version_info.minor}", "dist-packages")
    assert os.path.isfile(os.path.join(site, "guidescout", "models", "finding_treat", "scout1.safetensors")), site
    script = ("import guidescout, os; from guidescout import configs;"
              "root = configs.models_root(); assert root.startswith(os.environ['SITE']), root;"
              "env = guidescout.parallel_env(config='spread', mode='belief', p=0.3); pol = guidescout.load_policy('spread');"
              "obs, infos = env.reset(seed=1)\n"
              "while env.agents: obs, r, te, tr, infos = env.step(pol.act(obs, infos))\n"
              "print(guidescout.__file__, infos['scout_1']['final_steps'])")
    env = dict(os.environ, PYTHONPATH=site, SITE=site)
    run = subprocess.run(["/usr/bin/python3", "-c", script], cwd=prefix, env=env, capture_output=True, text=True)
    print(run.stdout, run.stderr)
    assert run.returncode == 0
    assert run.stdout.startswith(os.path.join(site, "guidescout")), run.stdout
print("install: ok")
