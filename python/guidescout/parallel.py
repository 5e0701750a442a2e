"""One world as a PettingZoo ParallelEnv: the scouts are the agents; the guide is the
environment's side of the link (or the caller's, with message=...)."""
import numpy as np

from . import render as _render
from .session import checked_episode, checked_seed
from .vector import VectorEnv


class ParallelEnv:
    """PettingZoo's ParallelEnv over one guidescout world.

    Agents "scout_1" .. "scout_M" observe (obs="decoded") what their receiver made
    of the noisy copies (the network's input: one byte per coordinate), or
    (obs="bits") the copies themselves, one bit per byte, copy after copy (the first
    infos[a]["channel_bits"] are what arrived). Every scout gets the team reward.
    infos[a]: held (it waits for the team's lock and stays still whatever it is
    given), check_failed, copies (V), bits_flipped, channel_bits, ber, episode, step;
    at the end also final_steps, final_return, final_digest (gs-eval's play digest).

    reset(seed=s) starts again from episode 0 of seed s (gs-eval --seed s, fresh
    copy counts); reset() plays the next episode, V carried over, as gs-eval does;
    reset(options={"episode": e}) plays episode e.
    """

    metadata = {"name": "guidescout_v0", "render_modes": ["ansi", "rgb_array", "human"], "is_parallelizable": True}

    def __init__(self, config=None, mode="crc", p=0.0, channel=None, obs="decoded", seed=None, noise_seed=None,
                 max_steps=5000, escape_loops=True, model="auto", message=None, render_mode=None):
        if render_mode not in (None, "ansi", "rgb_array", "human"):
            raise ValueError(f"render_mode: {render_mode!r} (None, 'ansi', 'rgb_array' or 'human')")
        self._env = VectorEnv(1, config=config, mode=mode, p=p, channel=channel, obs=obs, seed=seed,
                              noise_seed=noise_seed, max_steps=max_steps, escape_loops=escape_loops, model=model,
                              message=message, _autoreset=False)
        self.config, self.model_dir, self.render_mode = self._env.config, self._env.model_dir, render_mode
        self.possible_agents = list(self._env.possible_agents)
        self.agents = []
        self._next_episode = None  # None: the fresh session's episode 0 is ready
        self._spaces = {a: self._env.new_spaces() for a in self.possible_agents}

    @property
    def unwrapped(self):
        return self

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def observation_space(self, agent):
        return self._space(agent)[0]

    def action_space(self, agent):
        return self._space(agent)[1]

    def _space(self, agent):
        if agent not in self._spaces:
            raise ValueError(f"agent: {agent!r} is not one of {self.possible_agents}")
        return self._spaces[agent]

    def reset(self, seed=None, options=None):
        episode = (options or {}).get("episode")
        session = self._env._session
        begun = None  # the episode the session has begun already, if any
        if seed is not None:
            self._env._seed = checked_seed(seed)
            session.reset(self._env._seed)
            begun = 0
            for i, a in enumerate(self.possible_agents):  # so that action_space(a).sample() replays too
                for space in self._spaces[a]:
                    space.seed(self._env._seed + i)
        elif self._next_episode is None:
            begun = 0  # the fresh session's
        if episode is not None:
            wanted = checked_episode(episode)
            if wanted != begun:
                session.begin(0, wanted)
            begun = wanted
        if begun is None:
            begun = self._next_episode
            session.begin(0, begun)
        self._next_episode = begun + 1
        self.agents = list(self.possible_agents)
        observations, _, _, _, info = self._env._outputs_after_transmit()
        return self._per_agent(observations), self._infos(info, ended=False)

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step: the episode has ended; call reset()")
        if not isinstance(actions, dict) or set(actions) != set(self.agents):
            got = sorted(actions) if isinstance(actions, dict) else type(actions).__name__
            raise ValueError(f"actions: a dict with an action for each of {self.agents} is needed (got {got})")
        chosen = np.array([[int(actions[a]) for a in self.possible_agents]], dtype=np.int64)
        self._env._session.step(chosen)
        ended_info = self._env._session.outputs()
        terminated, truncated = bool(ended_info[2][0]), bool(ended_info[3][0])
        ended = terminated or truncated
        if ended:
            observations, rewards, _, _, info = ended_info
            rewards = np.repeat(rewards[:, None], len(self.possible_agents), axis=1)
        else:
            observations, rewards, _, _, info = self._env._outputs_after_transmit()
        agents = self.agents
        if ended:
            self.agents = []
        return (self._per_agent(observations, agents), {a: float(rewards[0, i]) for i, a in self._indexed(agents)},
                {a: terminated for a in agents}, {a: truncated for a in agents}, self._infos(info, ended, agents))

    def _indexed(self, agents):
        return [(self.possible_agents.index(a), a) for a in agents]

    def _per_agent(self, observations, agents=None):
        return {a: observations[0, i] for i, a in self._indexed(agents or self.possible_agents)}

    def _infos(self, info, ended, agents=None):
        out = {}
        bits = int(info["channel_bits"][0])
        for i, a in self._indexed(agents or self.possible_agents):
            flipped = int(info["bits_flipped"][0, i])
            row = {"held": bool(info["held"][0, i]), "check_failed": bool(info["check_failed"][0, i]),
                   "copies": int(info["copies"][0]), "bits_flipped": flipped, "channel_bits": bits,
                   "ber": flipped / bits if bits else 0.0, "episode": int(info["episode"][0]),
                   "step": int(info["step"][0])}
            if ended:
                row.update(final_steps=int(info["final_steps"][0]), final_return=int(info["final_return"][0]),
                           final_digest=f"{int(info['final_digest'][0]):016x}")
            out[a] = row
        return out

    def state(self):
        """The guide's view of the world (fields,): for a centralised critic, never a scout's input."""
        return self._env.states()[0]

    def render(self):
        if self.render_mode is None:
            return None
        if self.render_mode == "human":
            print(_render.draw(self._env._session, 0, "ansi"))
            return None
        return _render.draw(self._env._session, 0, self.render_mode)

    def close(self):
        self._env.close()


def parallel_env(**kwargs):
    """ParallelEnv(config=..., mode=..., p=..., channel=..., obs=..., ...)."""
    return ParallelEnv(**kwargs)
