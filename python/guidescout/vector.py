"""N worlds stepped together in C++, EnvPool-style: arrays in, arrays out."""
import numpy as np

from . import render as _render
from .session import checked_seed, make_session, send_messages
from .spaces import Box, Discrete


class VectorEnv:
    """num_envs worlds of one mode. World i plays episodes i, i + N, i + 2N, ... and
    starts its next one in the step its episode ends (the observation returned is
    the new episode's; info["final_steps"], ["final_return"] hold the finished one's).

    seed_stream="train" draws the worlds from gs-train's stream (apart from the
    evaluation worlds, which "eval", the default, gives as gs-eval does).

    step(actions) takes a (num_envs, scouts) int array (0..4: up, left, right, down,
    stay), or None to let the loaded model act, and returns
      observations (num_envs, scouts, size) uint8, rewards (num_envs, scouts) float32
      (the team reward, to every scout), terminations and truncations (num_envs,) bool,
      info: dict of arrays (held, check_failed, bits_flipped, copies, channel_bits,
      episode, step, final_steps, final_return, final_digest).
    A scout whose info["held"] is set waits for its team's lock (mode belief) and
    stays still whatever action it is given.
    """

    def __init__(self, num_envs=1, config=None, mode="crc", p=0.0, channel=None, obs="decoded", threads=1,
                 seed=None, noise_seed=None, max_steps=5000, escape_loops=True, model="auto", message=None,
                 seed_stream="eval", _autoreset=True):
        if message is not None and not callable(message):
            raise ValueError("message: must be a function (states, rewards) -> bits")
        self.config, self._session, self.model_dir = make_session(
            config, mode, p, channel, obs, num_envs, threads, seed, noise_seed, max_steps, escape_loops, model,
            _autoreset, message is not None, seed_stream)
        self.mode, self.p, self.obs = mode, float(p), obs
        self._message = message
        self._seed = self.config.eval_seed if seed is None else int(seed)
        self.num_envs = self._session.num_envs
        self.possible_agents = [f"scout_{i + 1}" for i in range(self._session.scouts)]
        self.single_observation_space, self.single_action_space = self.new_spaces()

    def new_spaces(self):
        """(observation space, action space) of one scout, fresh objects (each seeded on its own)."""
        high = 255 if self.obs == "decoded" else 1
        return Box(0, high, (self._session.observation_size,), np.uint8), Discrete(5)

    @property
    def frame_bits(self):
        """Bits of one copy of the mode's frame."""
        return self._session.frame_bits

    @property
    def max_copies(self):
        """The most copies (V) the mode's guide sends of a frame."""
        return self._session.max_copies

    @property
    def message_bits(self):
        """The most bits a message of the caller's own may have: the paper's budget."""
        return self._session.message_bits

    def reset(self, seed=None):
        """Every world from its first episode (fresh copy counts); `seed` as gs-eval's --seed."""
        if seed is not None:
            self._seed = checked_seed(seed)
        self._session.reset(self._seed)
        return self._outputs_after_transmit()[0], self._session.outputs()[4]

    def step(self, actions):
        self._session.step(actions)
        return self._outputs_after_transmit()

    def _outputs_after_transmit(self):
        if self._message is not None:
            send_messages(self._session, self._message)
        obs, rewards, terminated, truncated, info = self._session.outputs()
        rewards = np.repeat(rewards[:, None], len(self.possible_agents), axis=1)
        return obs, rewards, terminated, truncated, info

    def states(self):
        """The guide's view of each world (num_envs, fields): for a centralised critic, never a scout's input."""
        return self._session.states()

    def render(self, env=0, mode="ansi"):
        return _render.draw(self._session, env, mode)

    def close(self):
        self._session = None


def vector_env(num_envs=1, **kwargs):
    """VectorEnv(num_envs, config=..., mode=..., p=..., channel=..., obs=..., threads=...)."""
    return VectorEnv(num_envs, **kwargs)
