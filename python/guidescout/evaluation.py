"""Evaluating a model from Python: a vector env's worlds play episodes 0 .. n-1
between them (world i plays i, i + N, ...) with the model acting, and each finished
episode's length, team return and play digest is kept."""
import math

import numpy as np

from .policy import load_policy
from .vector import VectorEnv


def play_episodes(env, policy, episodes):
    """{episode: (steps, team return, play digest hex)} for episodes 0 .. episodes-1;
    policy None lets the env's own model act in C++ (step(None))."""
    obs, info = env.reset()
    done = {}
    while len(done) < episodes:
        before = info["episode"].copy()
        obs, _, terminated, truncated, info = env.step(None if policy is None else policy.act_batch(obs, info))
        for i in np.flatnonzero(terminated | truncated):
            if before[i] < episodes:
                done[int(before[i])] = (int(info["final_steps"][i]), int(info["final_return"][i]),
                                        f"{int(info['final_digest'][i]):016x}")
    return done


def evaluate(model, mode="norm", p=0.0, episodes=1000, num_envs=100, threads=2, **env_args):
    """(mean steps per episode, its 95% CI half-width) of `model` over `episodes` of
    gs-eval's evaluation episodes in `mode` at `p`. Each world is its own session, so
    under an adaptive V (crc, checksum, coded, belief) the figures are gs-eval's
    statistically, not episode for episode; under norm and noised they are its own."""
    num_envs = min(num_envs, episodes)
    env = VectorEnv(num_envs, config=model, mode=mode, p=p, threads=threads, **env_args)
    done = play_episodes(env, load_policy(model, num_envs=num_envs), episodes)
    steps = np.array([done[e][0] for e in range(episodes)], dtype=float)
    ci = 1.96 * steps.std(ddof=1) / math.sqrt(len(steps)) if len(steps) > 1 else 0.0
    return float(steps.mean()), float(ci)
