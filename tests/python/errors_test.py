#!/usr/bin/python3
"""Bad arguments raise ValueError naming the argument (and, for a config file, where in it)."""
import os
import tempfile
import sys
import unittest

import numpy as np

import guidescout


class BadArguments(unittest.TestCase):
    def raises(self, name, make):
        with self.assertRaises(ValueError) as caught:
            make()
        self.assertTrue(str(caught.exception).startswith(name + ":"), f"{name}: {caught.exception}")

    def test_constructor_arguments(self):
        for name, kwargs in [("mode", {"mode": "fast"}), ("mode", {"mode": 3}), ("p", {"p": 0.7}),
                             ("p", {"p": "0.1"}), ("channel", {"channel": "laser"}), ("obs", {"obs": "pixels"}),
                             ("max_steps", {"max_steps": 0}), ("seed", {"seed": -1}), ("noise_seed", {"noise_seed": 1.5}),
                             ("config", {"config": "no_such_world"}), ("model", {"model": "/no/such/folder"}),
                             ("model", {"mode": "belief", "model": None}), ("render_mode", {"render_mode": "svg"}),
                             ("obs", {"obs": "decoded", "message": lambda s, r: s}),
                             ("message", {"obs": "bits", "message": "not a function"})]:
            self.raises(name, lambda: guidescout.parallel_env(**kwargs))
        self.raises("num_envs", lambda: guidescout.vector_env(0))
        self.raises("threads", lambda: guidescout.vector_env(2, threads=0))

    def test_a_bad_config_file_is_named_with_its_line(self):
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "bad.yaml")
            with open(path, "w") as f:
                f.write("scenario: finding_treat\ngrid: 300\n")
            with self.assertRaises(ValueError) as caught:
                guidescout.parallel_env(config=path)
            self.assertIn(f"{path}:2:", str(caught.exception))
            self.assertIn("grid", str(caught.exception))

    def test_step_arguments(self):
        env = guidescout.parallel_env()
        env.reset(seed=1)
        self.raises("actions", lambda: env.step({"scout_1": 0}))
        self.raises("actions", lambda: env.step({"scout_1": 0, "scout_2": 5}))
        self.raises("actions", lambda: env.step([0, 0]))
        self.raises("seed", lambda: env.reset(seed="one"))
        self.raises("options['episode']", lambda: env.reset(options={"episode": -2}))
        self.raises("agent", lambda: env.observation_space("scout_9"))
        vec = guidescout.vector_env(3, model=None)
        self.raises("actions", lambda: vec.step(np.zeros((3,), dtype=np.int64)))
        self.raises("actions", lambda: vec.step(np.full((3, 2), -1)))
        self.raises("actions", lambda: vec.step(None))  # no model to act by
        short = guidescout.vector_env(2, obs="bits", message=lambda s, r: np.ones((2, 5000), dtype=np.uint8))
        self.raises("message", short.reset)
        two_valued = guidescout.vector_env(2, obs="bits", message=lambda s, r: np.full((2, 8), 2, dtype=np.uint8))
        self.raises("message", two_valued.reset)

    def test_a_policy_for_a_missing_model(self):
        self.raises("config", lambda: guidescout.load_policy("/no/such/model"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])  # ctest passes the bin folder, which these tests do not need
