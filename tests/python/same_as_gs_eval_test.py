#!/usr/bin/python3
"""The binding plays gs-eval's episodes: the shipped models through parallel_env and
load_policy (crc and belief, FindingTreat and Spread) and through vector_env, each
episode's length, team return and play digest equal to gs-eval's JSON.

usage: same_as_gs_eval_test.py BIN_DIR"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import guidescout

BIN = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(guidescout._core.SOURCE_DIR, "build", "bin")
EPISODES = 25


def gs_eval(model, mode, p, episodes=EPISODES):
    cfg = guidescout.load_config(model)
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "eval.json")
        subprocess.run([os.path.join(BIN, "gs-eval"), "--config", cfg.source, "--mode", mode, "--p", str(p),
                        "--episodes", str(episodes), "--threads", "1", "--json", out],
                       check=True, capture_output=True)
        with open(out) as f:
            row = json.load(f)["rows"][0]
    return row["episode_steps"], row["episode_returns"], row["episode_digests"]


def through_parallel_env(model, mode, p, episodes=EPISODES):
    env = guidescout.parallel_env(config=model, mode=mode, p=p)
    policy = guidescout.load_policy(model)
    steps, returns, digests = [], [], []
    for e in range(episodes):
        obs, infos = env.reset(seed=env.config.eval_seed) if e == 0 else env.reset()
        while env.agents:
            obs, _, _, _, infos = env.step(policy.act(obs, infos))
        last = infos["scout_1"]
        steps.append(last["final_steps"])
        returns.append(last["final_return"])
        digests.append(last["final_digest"])
    return steps, returns, digests


def through_vector_env(model, mode, p, num_envs, episodes, by_model_in_cpp=False):
    """{episode: (steps, return, digest)} of episodes 0 .. episodes-1, played by num_envs worlds."""
    env = guidescout.vector_env(num_envs, config=model, mode=mode, p=p, threads=2)
    policy = None if by_model_in_cpp else guidescout.load_policy(model, num_envs=num_envs)
    return guidescout.play_episodes(env, policy, episodes)


class SameAsGsEval(unittest.TestCase):
    def check_parallel(self, model, mode, p):
        self.assertEqual(through_parallel_env(model, mode, p), gs_eval(model, mode, p))

    def test_finding_treat_crc(self):
        self.check_parallel("finding_treat", "crc", 0.2)

    def test_finding_treat_belief(self):
        self.check_parallel("finding_treat", "belief", 0.4)

    def test_spread_crc(self):
        self.check_parallel("spread", "crc", 0.1)

    def test_spread_belief(self):
        self.check_parallel("spread", "belief", 0.3)

    def test_three_scouts_belief(self):
        self.check_parallel("finding_treat_7x7_3", "belief", 0.3)

    def test_vector_env_worlds_play_their_own_episodes(self):
        # Each world is its own session (copy counts carried within it), so under a
        # fixed V (norm, noised) world i's episodes i, i + N, ... equal gs-eval's.
        steps, returns, digests = gs_eval("finding_treat", "noised", 0.01, episodes=24)
        for by_model_in_cpp in (False, True):
            done = through_vector_env("finding_treat", "noised", 0.01, 4, 24, by_model_in_cpp)
            self.assertEqual([done[e] for e in range(24)], list(zip(steps, returns, digests)))

    def test_one_world_vector_env_is_gs_eval_in_crc(self):
        steps, returns, digests = gs_eval("finding_treat", "crc", 0.3, episodes=15)
        done = through_vector_env("finding_treat", "crc", 0.3, 1, 15)
        self.assertEqual([done[e] for e in range(15)], list(zip(steps, returns, digests)))


if __name__ == "__main__":
    unittest.main()
