"""The shipped models acting from Python, exactly as gs-eval's scouts act: the Eigen
network with its loop escape, per world and scout."""
import numpy as np

from . import _core
from .configs import load_config, resolve_config


class Policy:
    """A trained model (one network per scout). act() for a ParallelEnv's dicts,
    act_batch() for a VectorEnv's arrays (obs='decoded' both). `seed` is the run's
    evaluation seed (gs-eval's --seed) and the loop escape draws from its policy
    seed (policy_seed in gs/base/rng.h), as gs-eval's scouts do: the same seed as
    the env's gives gs-eval's episodes."""

    def __init__(self, model, num_envs=1, seed=None, escape_loops=True):
        path = resolve_config(model)
        cfg = load_config(path)
        self.model_dir = cfg.model_dir
        self.scouts = cfg.scouts
        self.agents = [f"scout_{i + 1}" for i in range(self.scouts)]
        seed = cfg.eval_seed if seed is None else int(seed)
        self._batch = _core.BatchPolicy(cfg.model_dir, cfg.scouts, int(num_envs), seed, bool(escape_loops))

    def act_batch(self, observations, info):
        """(num_envs, scouts) actions for a VectorEnv's observations and info."""
        return self._batch.act(observations, info["episode"], info["held"])

    def act(self, observations, infos):
        """{agent: action} for a ParallelEnv's observations and infos (one world)."""
        if self._batch.num_envs != 1:
            raise ValueError("act: this policy was made for a VectorEnv (num_envs > 1); use act_batch")
        obs = np.stack([np.asarray(observations[a], dtype=np.uint8) for a in self.agents])[None]
        episodes = np.array([infos[self.agents[0]]["episode"]], dtype=np.int64)
        held = np.array([[infos[a]["held"] for a in self.agents]], dtype=np.uint8)
        actions = self._batch.act(obs, episodes, held)[0]
        return {a: int(actions[i]) for i, a in enumerate(self.agents)}


def load_policy(model, num_envs=1, seed=None, escape_loops=True):
    """The model in folder `model` (or a shipped one by name: "finding_treat", ...)."""
    return Policy(model, num_envs=num_envs, seed=seed, escape_loops=escape_loops)
