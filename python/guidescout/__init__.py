"""guidescout from Python: the Guide-and-Scout worlds, the noisy link and the
scouts' receivers of the C++ core, behind a PettingZoo-shaped API.

    import guidescout
    env = guidescout.parallel_env(config="finding_treat", mode="crc", p=0.1)
    observations, infos = env.reset(seed=1)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

`vector_env(num_envs=N, ...)` steps N worlds in one call (numpy in and out, the GIL
released); `load_policy(model_dir)` acts with a shipped model exactly as gs-eval's
scouts do. docs/PYTHON.md walks through training and evaluation.
"""
from ._core import ACTIONS, MODES, Config
from .configs import load_config, resolve_config
from .evaluation import evaluate, play_episodes
from .model_files import read_safetensors, save_model, write_safetensors
from .parallel import ParallelEnv, parallel_env
from .policy import Policy, load_policy
from .vector import VectorEnv, vector_env

__all__ = ["ACTIONS", "MODES", "Config", "ParallelEnv", "Policy", "VectorEnv", "evaluate", "load_config",
           "load_policy", "parallel_env", "play_episodes", "read_safetensors", "resolve_config", "save_model",
           "vector_env", "write_safetensors"]
