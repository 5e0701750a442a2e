#!/usr/bin/python3
"""The PettingZoo-shaped contract of guidescout.parallel_env and vector_env: agents,
shapes and dtypes, terminations and truncations, seeding, rendering, holds."""
import sys
import unittest

import numpy as np

import guidescout


def random_actions(env, rng):
    return {a: int(rng.integers(5)) for a in env.agents}


def play(env, seed, episodes, actions_seed=7):
    """Every (observation, reward) of `episodes` episodes under seeded random actions."""
    rng = np.random.default_rng(actions_seed)
    trace = []
    for e in range(episodes):
        obs, _ = env.reset(seed=seed) if e == 0 else env.reset()
        trace.append(np.concatenate([obs[a] for a in env.possible_agents]))
        while env.agents:
            obs, rewards, _, _, _ = env.step(random_actions(env, rng))
            trace.append(np.concatenate([obs[a] for a in env.possible_agents] + [[rewards["scout_1"]]]))
    return trace


class ParallelEnvContract(unittest.TestCase):
    def test_agents_and_spaces(self):
        env = guidescout.parallel_env(config="finding_treat_7x7_3", mode="crc", p=0.1)
        self.assertEqual(env.possible_agents, ["scout_1", "scout_2", "scout_3"])
        self.assertEqual(env.agents, [])
        obs, infos = env.reset(seed=3)
        self.assertEqual(env.agents, env.possible_agents)
        self.assertEqual(set(obs), set(env.agents))
        self.assertEqual(set(infos), set(env.agents))
        for a in env.agents:
            space = env.observation_space(a)
            self.assertEqual(space.shape, (2 * (1 + 3 + 3),))
            self.assertEqual(obs[a].dtype, np.uint8)
            self.assertTrue(space.contains(obs[a]))
            self.assertEqual(env.action_space(a).n, 5)
            self.assertTrue(env.action_space(a).contains(env.action_space(a).sample()))
        bits = guidescout.parallel_env(config="finding_treat_7x7_3", mode="crc", obs="bits")
        self.assertEqual(bits.observation_space("scout_1").shape, (bits._env.max_copies * bits._env.frame_bits,))

    def test_step_returns_one_entry_per_agent_and_the_episode_ends_for_all(self):
        env = guidescout.parallel_env(mode="crc", p=0.1)
        env.reset(seed=1)
        rng = np.random.default_rng(0)
        steps = 0
        while env.agents:
            agents = list(env.agents)
            obs, rewards, terminations, truncations, infos = env.step(random_actions(env, rng))
            steps += 1
            for d in (obs, rewards, terminations, truncations, infos):
                self.assertEqual(set(d), set(agents))
            self.assertEqual(len(set(rewards.values())), 1, "the team reward, to every scout")
            self.assertEqual(len(set(terminations.values())), 1)
        self.assertTrue(terminations["scout_1"])
        self.assertFalse(truncations["scout_1"])
        self.assertEqual(infos["scout_1"]["final_steps"], steps)
        self.assertEqual(infos["scout_1"]["step"], steps)
        with self.assertRaises(RuntimeError):
            env.step({"scout_1": 0, "scout_2": 0})

    def test_the_step_cap_truncates(self):
        env = guidescout.parallel_env(mode="norm", max_steps=3)
        env.reset(seed=1)
        for _ in range(3):
            _, _, terminations, truncations, infos = env.step({"scout_1": 4, "scout_2": 4})  # both stay
        self.assertEqual(truncations, {"scout_1": True, "scout_2": True})
        self.assertEqual(terminations, {"scout_1": False, "scout_2": False})
        self.assertEqual(env.agents, [])
        self.assertEqual(infos["scout_1"]["final_return"], 3 * (-1 - 2 * 2))  # step -1, two treats left -2 each

    def test_the_same_seed_gives_the_same_episodes_and_another_seed_others(self):
        make = lambda: guidescout.parallel_env(mode="crc", p=0.2)
        a, b = play(make(), 5, 4), play(make(), 5, 4)
        self.assertEqual(len(a), len(b))
        self.assertTrue(all(np.array_equal(x, y) for x, y in zip(a, b)))
        c = play(make(), 6, 4)
        self.assertFalse(len(a) == len(c) and all(np.array_equal(x, y) for x, y in zip(a, c)))

    def test_reset_with_a_seed_seeds_the_action_spaces(self):
        def samples(seed):
            env = guidescout.parallel_env()
            env.reset(seed=seed)
            return [int(env.action_space(a).sample()) for _ in range(20) for a in env.agents]
        self.assertEqual(samples(3), samples(3))
        self.assertNotEqual(samples(3), samples(4))

    def test_reset_plays_the_next_episode_and_options_pick_one(self):
        env = guidescout.parallel_env(mode="norm")
        seen = []
        for e in range(8):
            obs, infos = env.reset(seed=2) if e == 0 else env.reset()
            seen.append(obs["scout_1"].copy())
            self.assertEqual(infos["scout_1"]["episode"], e)
        obs, infos = env.reset(options={"episode": 5})
        self.assertEqual(infos["scout_1"]["episode"], 5)
        np.testing.assert_array_equal(obs["scout_1"], seen[5])
        _, infos = env.reset()
        self.assertEqual(infos["scout_1"]["episode"], 6)

    def test_norm_observations_are_the_guides_view(self):
        env = guidescout.parallel_env(mode="norm")
        obs, _ = env.reset(seed=4)
        rng = np.random.default_rng(1)
        while env.agents:
            for a in env.agents:
                np.testing.assert_array_equal(obs[a], env.state())
            obs, *_ = env.step(random_actions(env, rng))

    def test_render(self):
        env = guidescout.parallel_env(config="spread", render_mode="ansi")
        env.reset(seed=1)
        text = env.render()
        self.assertIn("G", text)
        self.assertIn("Goals held", text)
        env = guidescout.parallel_env(render_mode="rgb_array")
        env.reset(seed=1)
        image = env.render()
        self.assertEqual(image.shape, (5 * 24, 5 * 24, 3))
        self.assertEqual(image.dtype, np.uint8)
        scout = env._env._session.scene(0)["scouts"][0]
        centre = image[scout[0] * 24 + 12, scout[1] * 24 + 12]
        np.testing.assert_array_equal(centre, [31, 119, 180])
        self.assertIsNone(guidescout.parallel_env().render())

    def test_a_scout_waiting_for_the_lock_stays_whatever_it_is_given(self):
        env = guidescout.parallel_env(mode="belief", p=0.45)
        held_steps = 0
        for e in range(20):
            _, infos = env.reset(seed=1) if e == 0 else env.reset()
            while env.agents and any(i["held"] for i in infos.values()):
                before = env.state().copy()
                _, _, _, _, infos_next = env.step({a: 0 for a in env.agents})  # all up, were they free to
                for i, a in enumerate(env.possible_agents):
                    if infos[a]["held"]:
                        np.testing.assert_array_equal(env.state()[2 + 2 * i:4 + 2 * i], before[2 + 2 * i:4 + 2 * i])
                        held_steps += 1
                infos = infos_next
        self.assertGreater(held_steps, 0, "at p = 0.45 a team takes more than a frame to lock")


class VectorEnvContract(unittest.TestCase):
    def test_shapes(self):
        env = guidescout.vector_env(6, mode="crc", p=0.1)
        obs, info = env.reset(seed=1)
        self.assertEqual(obs.shape, (6, 2, 10))
        obs, rewards, terminations, truncations, info = env.step(np.zeros((6, 2), dtype=np.int64))
        self.assertEqual(rewards.shape, (6, 2))
        self.assertEqual(rewards.dtype, np.float32)
        self.assertEqual(terminations.shape, (6,))
        self.assertEqual(terminations.dtype, np.bool_)
        for key in ("held", "check_failed", "bits_flipped"):
            self.assertEqual(info[key].shape, (6, 2))
        for key in ("copies", "channel_bits", "episode", "step", "final_steps", "final_return", "final_digest"):
            self.assertEqual(info[key].shape, (6,))

    def test_the_thread_count_changes_nothing(self):
        def trace(threads):
            env = guidescout.vector_env(37, mode="crc", p=0.2, threads=threads)
            env.reset(seed=9)
            rng = np.random.default_rng(3)
            out = []
            for _ in range(150):
                obs, rewards, term, trunc, info = env.step(rng.integers(0, 5, size=(37, 2)))
                out.append((obs, rewards, term, info["episode"], info["bits_flipped"], info["final_digest"]))
            return out
        one, two = trace(1), trace(2)
        for a, b in zip(one, two):
            for x, y in zip(a, b):
                np.testing.assert_array_equal(x, y)

    def test_a_finished_world_starts_its_next_episode(self):
        n = 5
        env = guidescout.vector_env(n, mode="crc", p=0.0)
        _, info = env.reset(seed=1)
        np.testing.assert_array_equal(info["episode"], np.arange(n))
        rng = np.random.default_rng(2)
        finished = 0
        for _ in range(400):
            before = info["episode"].copy()
            _, _, term, trunc, info = env.step(rng.integers(0, 5, size=(n, 2)))
            ended = term | trunc
            np.testing.assert_array_equal(info["episode"], np.where(ended, before + n, before))
            np.testing.assert_array_equal(info["step"][ended], 0)
            finished += int(ended.sum())
        self.assertGreater(finished, 5)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])  # ctest passes the bin folder, which these tests do not need
