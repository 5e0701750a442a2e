"""Observation and action spaces: Gymnasium's classes when it is installed (Debian 12
ships none), else small stand-ins with the attributes learners use (shape, dtype, n,
sample(), contains(), seed())."""
import numpy as np

try:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box, Discrete
except ImportError:
    class _Space:
        def __init__(self, shape, dtype, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

    class Discrete(_Space):
        """{start, ..., start + n - 1}."""

        def __init__(self, n, seed=None, start=0):
            super().__init__((), np.int64, seed)
            self.n = int(n)
            self.start = int(start)

        def sample(self):
            return np.int64(self.start + self.np_random.integers(self.n))

        def contains(self, x):
            try:
                v = int(x)
            except (TypeError, ValueError):
                return False
            return v == x and self.start <= v < self.start + self.n

        def __repr__(self):
            return f"Discrete({self.n})"

    class Box(_Space):
        """Arrays of `shape` with every value in [low, high]."""

        def __init__(self, low, high, shape, dtype, seed=None):
            super().__init__(shape, dtype, seed)
            self.low = np.full(self.shape, low, dtype=self.dtype)
            self.high = np.full(self.shape, high, dtype=self.dtype)

        def sample(self):
            return self.np_random.integers(self.low, self.high, size=self.shape, endpoint=True).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.flat[0]}, {self.high.flat[0]}, {self.shape}, {self.dtype})"

__all__ = ["Box", "Discrete"]
