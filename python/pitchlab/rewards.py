"""Rewards, computed from the observations (layout: python/README.md) and the goals of
the step. Works on one observation (70,) or a batch (n, 70).

    reward="goal_difference"   +1 per goal scored, -1 per goal conceded (the default)
    reward="goals"             +1 per goal scored
    reward={"goal": 1, "concede": -1, "ball_progress": 0.1, "approach": 0.05,
            "energy": 0.001}  weighted terms (missing weights are 0):
        goal           goals scored this step
        concede        goals conceded this step (give it a negative weight)
        ball_progress  the ball's advance towards their goal, in half field lengths
        approach       how much closer our nearest robot got to the ball (m)
        energy         minus the mean squared normalised wheel speed of the action
    reward=callable    f(prev_obs, obs, goals_for, goals_against, action) -> reward
The shaped terms are 0 on a step where the referee moved the ball (a restart).
"""

import numpy as np

BALL = slice(0, 2)
US = slice(4, 34)
TERMS = ("goal", "concede", "ball_progress", "approach", "energy")


def _nearest_distance(obs):
    us = obs[..., US].reshape(obs.shape[:-1] + (5, 6))[..., :2]
    d = np.linalg.norm(us - obs[..., None, BALL], axis=-1)
    return d.min(axis=-1)


class Reward:
    def __init__(self, spec, half_length):
        self._half_length = half_length
        self._fn = None
        if callable(spec):
            self._fn = spec
            self.weights = None
            return
        if spec == "goal_difference":
            spec = {"goal": 1.0, "concede": -1.0}
        elif spec == "goals":
            spec = {"goal": 1.0}
        if not isinstance(spec, dict):
            raise ValueError("reward must be 'goal_difference', 'goals', a dict of weights "
                             f"for {', '.join(TERMS)} or a callable; got {spec!r}")
        unknown = set(spec) - set(TERMS)
        if unknown:
            raise ValueError(f"unknown reward term(s) {sorted(unknown)}; known: "
                             f"{', '.join(TERMS)}")
        self.weights = {k: float(spec.get(k, 0.0)) for k in TERMS}

    def __call__(self, prev_obs, obs, goals_for, goals_against, action, restart):
        if self._fn is not None:
            return self._fn(prev_obs, obs, goals_for, goals_against, action)
        w = self.weights
        # In float64 whatever the shape, so one game and a batch compute alike.
        prev_obs = np.asarray(prev_obs, np.float64)
        obs = np.asarray(obs, np.float64)
        r = w["goal"] * np.asarray(goals_for, np.float64)
        r = r + w["concede"] * np.asarray(goals_against, np.float64)
        shaped = 0.0
        if w["ball_progress"]:
            shaped = shaped + w["ball_progress"] * (
                (obs[..., 0] - prev_obs[..., 0]) / self._half_length)
        if w["approach"]:
            shaped = shaped + w["approach"] * (
                _nearest_distance(prev_obs) - _nearest_distance(obs))
        if not np.isscalar(shaped) or shaped != 0.0:
            r = r + np.where(restart, 0.0, shaped)
        if w["energy"]:
            a = np.asarray(action, np.float64)
            # A non-finite action forfeits the match (env.py); its step's energy is 0,
            # never a NaN reward.
            a = np.where(np.isfinite(a), a, 0.0)
            a = a.reshape(np.shape(r) + (-1,)) if np.ndim(r) else a.reshape(-1)
            r = r - w["energy"] * np.mean(np.square(a), axis=-1)
        return r
