#!/usr/bin/python3
"""obs="bits": the raw noisy copies. What arrives differs from what was sent in exactly
the bits the channel says it flipped, the rate of flips is the channel's p, and a
caller's own message crosses the same channel."""
import math
import sys
import unittest

import numpy as np

import guidescout


class RawCopies(unittest.TestCase):
    def test_the_received_bits_differ_from_the_sent_frame_by_the_flips(self):
        # norm and noised send the same frame (one copy, no check); at step 0 of an
        # episode both show the same world, so their bits differ by the noise alone.
        clean = guidescout.vector_env(64, mode="norm", obs="bits")
        noisy = guidescout.vector_env(64, mode="noised", p=0.1, obs="bits")
        sent, _ = clean.reset(seed=3)
        got, info = noisy.reset(seed=3)
        distance = (sent != got).sum(axis=2)
        np.testing.assert_array_equal(distance, info["bits_flipped"])
        self.assertGreater(int(distance.sum()), 0)
        np.testing.assert_array_equal(info["channel_bits"], noisy.frame_bits)

    def test_the_flip_rate_is_the_channels_p(self):
        for p in (0.05, 0.3):
            env = guidescout.vector_env(256, mode="crc", p=p, obs="bits", threads=2)
            env.reset(seed=1)
            rng = np.random.default_rng(0)
            flipped = sent = 0
            for _ in range(40):
                _, _, _, _, info = env.step(rng.integers(0, 5, size=(256, 2)))
                flipped += int(info["bits_flipped"].sum())
                sent += int(info["channel_bits"].sum()) * 2
            sigma = math.sqrt(p * (1 - p) / sent)
            self.assertLess(abs(flipped / sent - p), 5 * sigma, f"p = {p}: BER {flipped / sent}")

    def test_only_the_copies_that_arrived_are_set(self):
        env = guidescout.vector_env(32, mode="crc", p=0.2, obs="bits")
        obs, info = env.reset(seed=1)
        self.assertEqual(obs.shape[2], env.max_copies * env.frame_bits)
        for i in range(32):
            arrived = info["channel_bits"][i]
            self.assertEqual(arrived, info["copies"][i] * env.frame_bits)
            self.assertFalse(obs[i, :, arrived:].any())
            self.assertTrue(obs[i, :, :arrived].any())

    def test_a_message_of_the_callers_own_crosses_the_channel(self):
        length = 200
        ones = lambda states, rewards: np.ones((len(states), length), dtype=np.uint8)
        env = guidescout.parallel_env(mode="noised", p=0.0, obs="bits", message=ones)
        obs, infos = env.reset(seed=1)
        budget = env.observation_space("scout_1").shape[0]
        self.assertEqual(budget, env.config.budget_bits)
        np.testing.assert_array_equal(obs["scout_1"][:length], 1)
        self.assertFalse(obs["scout_1"][length:].any())
        self.assertEqual(infos["scout_1"]["channel_bits"], length)
        noisy = guidescout.vector_env(128, mode="noised", p=0.25, obs="bits", message=ones)
        obs, info = noisy.reset(seed=1)
        np.testing.assert_array_equal((obs[:, :, :length] == 0).sum(axis=2), info["bits_flipped"])
        rate = info["bits_flipped"].sum() / (128 * 2 * length)
        self.assertLess(abs(rate - 0.25), 5 * math.sqrt(0.25 * 0.75 / (128 * 2 * length)))

    def test_the_message_function_sees_the_guides_view(self):
        seen = []

        def coordinates(states, rewards):
            seen.append((states.copy(), rewards.copy()))
            return np.unpackbits(states.astype(np.uint8), axis=1)

        env = guidescout.parallel_env(mode="norm", obs="bits", message=coordinates)
        obs, _ = env.reset(seed=2)
        np.testing.assert_array_equal(seen[-1][0][0], env.state())
        np.testing.assert_array_equal(np.packbits(obs["scout_1"][:8 * 10]), env.state())
        _, rewards, *_ = env.step({"scout_1": 4, "scout_2": 4})
        self.assertEqual(int(seen[-1][1][0]), rewards["scout_1"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])  # ctest passes the bin folder, which these tests do not need
