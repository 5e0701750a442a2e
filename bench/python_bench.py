#!/usr/bin/python3
"""The Python module's speed: agent-steps per second from Python through
guidescout.vector_env (1,024 FindingTreat worlds, crc mode at p = 0.1, uniform random
actions drawn by numpy each step, 1 and 2 threads, decoded and bit observations),
and what one parallel_env.step costs (µs per call, against the same world stepped by a
1-world vector env, so the difference is the per-agent dicts).
Writes bench/results/python.json (atomically) and prints a table.

usage: bench/python_bench.py [BUILD_DIR]
"""
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build"), "python"))
import numpy as np  # noqa: E402

import guidescout  # noqa: E402
from results_file import write_results  # noqa: E402


def vector_rate(num_envs, threads, obs, mode="crc", seconds=3.0):
    env = guidescout.vector_env(num_envs, mode=mode, p=0.1, threads=threads, obs=obs)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    scouts = len(env.possible_agents)
    for _ in range(10):
        env.step(rng.integers(0, 5, size=(num_envs, scouts)))
    calls, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        env.step(rng.integers(0, 5, size=(num_envs, scouts)))
        calls += 1
    elapsed = time.perf_counter() - start
    return {"api": "vector_env", "num_envs": num_envs, "threads": threads, "obs": obs, "mode": mode, "p": 0.1,
            "calls": calls, "agent_steps_per_second": calls * num_envs * scouts / elapsed,
            "env_steps_per_second": calls * num_envs / elapsed, "us_per_call": elapsed / calls * 1e6}


def parallel_call_us(seconds=3.0):
    env = guidescout.parallel_env(mode="crc", p=0.1)
    rng = np.random.default_rng(1)
    env.reset(seed=1)
    calls, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        if not env.agents:
            env.reset()
        env.step({a: int(rng.integers(5)) for a in env.agents})
        calls += 1
    return (time.perf_counter() - start) / calls * 1e6, calls


def main():
    rows = [vector_rate(1024, t, obs) for obs in ("decoded", "bits") for t in (1, 2)]
    rows.append(vector_rate(1024, 2, "decoded", mode="belief"))
    one = vector_rate(1, 1, "decoded")
    one["api"] = "vector_env (1 world: the C++ step and the arrays)"
    rows.append(one)
    us, calls = parallel_call_us()
    rows.append({"api": "parallel_env.step", "num_envs": 1, "threads": 1, "obs": "decoded", "mode": "crc", "p": 0.1,
                 "calls": calls, "us_per_call": us, "agent_steps_per_second": 2e6 / us,
                 "overhead_us_over_vector_env": us - one["us_per_call"]})
    print(f"{'api':52} {'envs':>5} {'thr':>3} {'obs':>8} {'mode':>7} {'agent-steps/s':>14} {'us/call':>9}")
    for r in rows:
        print(f"{r['api']:52} {r['num_envs']:5} {r['threads']:3} {r['obs']:>8} {r['mode']:>7} "
              f"{r['agent_steps_per_second']:14,.0f} {r['us_per_call']:9.1f}")
    write_results("python", "python module: vector_env and parallel_env from Python (random actions)", rows)


if __name__ == "__main__":
    main()
