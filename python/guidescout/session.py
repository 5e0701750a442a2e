"""Checks the arguments both envs take and builds the C++ vector session under them.
Each bad argument raises ValueError naming it."""
import numbers

from . import _core
from .configs import load_config, model_dir_for


def _integer(name, value, low):
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:  # numpy ints are Integral
        raise ValueError(f"{name}: {value!r} (must be an integer >= {low})")
    return int(value)


def checked_seed(seed):
    return _integer("seed", seed, 0)


def checked_episode(episode):
    return _integer("options['episode']", episode, 0)


def make_session(config, mode, p, channel, obs, num_envs, threads, seed, noise_seed, max_steps, escape_loops,
                 model, autoreset, own_messages, seed_stream="eval"):
    """(the checked Config, the C++ VectorSession, the model folder or None)."""
    cfg = load_config(config)
    if not isinstance(mode, str) or mode not in _core.MODES:
        raise ValueError(f"mode: {mode!r} is not a mode ({', '.join(_core.MODES)})")
    if isinstance(p, bool) or not isinstance(p, numbers.Real) or not 0.0 <= p <= 0.5:
        raise ValueError(f"p: {p!r} (must be a number in [0, 0.5])")
    if channel is not None and not isinstance(channel, str):
        raise ValueError(f"channel: {channel!r} is not a channel model's name")
    if obs not in ("decoded", "bits"):
        raise ValueError(f"obs: {obs!r} is not an observation kind (decoded, bits)")
    if seed_stream not in ("eval", "train"):
        raise ValueError(f"seed_stream: {seed_stream!r} (eval: gs-eval's worlds; train: gs-train's)")
    num_envs = _integer("num_envs", num_envs, 1)
    threads = _integer("threads", threads, 1)
    max_steps = _integer("max_steps", max_steps, 1)
    seed = cfg.eval_seed if seed is None else _integer("seed", seed, 0)
    noise_seed = cfg.noise_seed if noise_seed is None else _integer("noise_seed", noise_seed, 0)
    model_dir = model_dir_for(cfg, model)
    if mode == "belief" and model_dir is None:
        raise ValueError("model: mode belief needs a model (its scouts predict their peers by it)")
    session = _core.VectorSession(cfg, mode, float(p), channel, num_envs, threads, seed, noise_seed,
                                  bool(escape_loops), max_steps, obs, autoreset, own_messages, model_dir,
                                  seed_stream)
    return cfg, session, model_dir


def send_messages(session, message):
    """Calls the caller's message function on the guide's view and sends its bits."""
    import numpy as np
    bits = np.asarray(message(session.states(), session.guide_rewards()))
    n, most = session.num_envs, session.message_bits
    if bits.ndim != 2 or bits.shape[0] != n or not 1 <= bits.shape[1] <= most:
        raise ValueError(f"message: returned shape {bits.shape}; (num_envs={n}, L) bits with 1 <= L <= {most} "
                         "(the paper's budget) are needed")
    padded = np.zeros((n, most), dtype=np.int64)
    padded[:, :bits.shape[1]] = bits
    session.transmit_messages(padded, np.full(n, bits.shape[1], dtype=np.int32))
