"""Space descriptions: gymnasium.spaces.Box when gymnasium is installed, else a small
Box with the same attributes (low, high, shape, dtype) and sample/contains."""

import numpy as np

try:
    from gymnasium.spaces import Box  # noqa: F401
except ImportError:

    class Box:
        """A box of shape `shape` between `low` and `high` (as gymnasium.spaces.Box)."""

        def __init__(self, low, high, shape, dtype=np.float32, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            """Uniform in the box where it is bounded, normal where it is not."""
            low = np.where(np.isfinite(self.low), self.low, 0.0)
            high = np.where(np.isfinite(self.high), self.high, 0.0)
            x = self.np_random.uniform(low, high, self.shape)
            unbounded = ~(np.isfinite(self.low) & np.isfinite(self.high))
            x = np.where(unbounded, self.np_random.normal(size=self.shape), x)
            return x.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and bool(np.all(x >= self.low))
                    and bool(np.all(x <= self.high)))

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
